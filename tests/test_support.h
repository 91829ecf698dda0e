#pragma once
// Small helpers shared by the test suites.

#include <Eigen/Core>
#include <QMetaType>
#include <cctype>
#include <initializer_list>
#include <limits>
#include <string>

Q_DECLARE_METATYPE(Eigen::VectorXd)

namespace airmotor::test {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A vector from a list: vec({1, 2, 3}).
inline Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values)
    v(k++) = x;
  return v;
}

/// Error messages are complete sentences: a capital first letter and a final full stop.
inline bool isSentence(const std::string& message) {
  return message.size() > 1 && std::isupper(static_cast<unsigned char>(message.front())) &&
         message.back() == '.';
}

}  // namespace airmotor::test
