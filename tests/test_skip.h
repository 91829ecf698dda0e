#pragma once
// Skips for a missing tool or package (issue 20, item 6). scripts/test.sh installs every
// dependency (scripts/setup.sh) and then sets AIRMOTOR_NO_SKIP=1: in that path a test that
// would skip for something missing fails instead, naming it, so that a run without the tool
// cannot pass for one with it. Outside it (a bare ctest on a machine without socat, say) the
// test skips as before. A skip that is not about an installation (a build configuration, say)
// stays a plain QSKIP.

#include <QString>
#include <QtTest>

namespace airmotor::test {

/// Whether skips for missing dependencies are failures (AIRMOTOR_NO_SKIP set to a non-zero
/// number).
inline bool skipsAreFailures() {
  return qEnvironmentVariableIntValue("AIRMOTOR_NO_SKIP") != 0;
}

}  // namespace airmotor::test

/// QSKIP(reason) for a missing tool or package, or QFAIL with the reason when AIRMOTOR_NO_SKIP
/// is set. `reason` is a const char* or a QString.
#define AIRMOTOR_SKIP(reason)                                                                 \
  do {                                                                                        \
    const QString airmotorSkipReason_ = QString(reason);                                      \
    if (::airmotor::test::skipsAreFailures())                                                 \
      QFAIL(qPrintable(airmotorSkipReason_ +                                                  \
                       QStringLiteral(" (AIRMOTOR_NO_SKIP is set: scripts/setup.sh installs " \
                                      "it, so this is a failure, not a skip)")));             \
    QSKIP(qPrintable(airmotorSkipReason_));                                                   \
  } while (false)
