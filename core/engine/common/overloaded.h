#pragma once

namespace airmotor {

/// A set of function objects as one overload set, for std::visit:
/// `std::visit(Overloaded{[](const A*) {...}, [](const B*) {...}}, variant)`. A visit whose set
/// has no function for one of the variant's alternatives does not compile.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace airmotor
