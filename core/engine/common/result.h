#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace airmotor {

/// A failure that user input (a file, an option, a device) can cause. The message is complete
/// and human-readable: it names the file, line and field, or the option, at fault.
struct Error {
  std::string message;
};

/// Either a value or an Error. Used for everything that can fail because of data, files,
/// devices or configuration; programmer errors are assertions instead.
template <class T>
class [[nodiscard]] Result {
 public:
  /// From anything T is constructible from (a value, an Eigen expression, ...).
  template <class U = T>
  requires(std::is_constructible_v<T, U&&> && !std::is_same_v<std::remove_cvref_t<U>, Error> &&
           !std::is_same_v<std::remove_cvref_t<U>, Result>)
      Result(U&& value)  // NOLINT(google-explicit-constructor)
      : state_(std::in_place_type<T>, std::forward<U>(value)) {}
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  /// The value; only valid when ok().
  const T& value() const& { return std::get<T>(state_); }
  T& value() & { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  /// The error; only valid when !ok().
  const Error& error() const { return std::get<Error>(state_); }
  const std::string& message() const { return error().message; }

 private:
  std::variant<T, Error> state_;
};

/// Result of an operation that returns nothing but can fail.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : message_(std::move(error.message)), ok_(false) {}  // NOLINT

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
  bool ok_ = true;
};

}  // namespace airmotor
