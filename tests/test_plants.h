#pragma once
// Plants with closed-form behaviour, for testing loops, jobs and docks against.

#include <algorithm>
#include <stdexcept>
#include <string>

#include "plant/plant.h"

namespace airmotor::test {

// y(k+1) = a y(k) + b u(k), input limited to [-1, 2]: a closed form to check the loop against.
class FirstOrderPlant : public Plant {
 public:
  double a = 0.9, b = 0.5;
  int safeCalls = 0;
  bool throwAtStep = false;
  int failSampleAt = -1;  ///< sample() fails at this call (a lost device), -1 = never
  int samples = 0;        ///< sample() calls

  std::string name() const override { return "first-order test plant"; }
  double ts() const override { return ts_; }
  Status setTs(double ts) override {
    ts_ = ts;
    return {};
  }
  SignalInfo input() const override { return {"u", "V", -1.0, 2.0}; }
  SignalInfo output() const override { return {"y", "V", -100.0, 100.0}; }
  double safeInput() const override { return 0.0; }
  void reset(std::uint64_t) override { y_ = 0.0; }
  double measure() const override { return y_; }
  double step(double u) override {
    if (throwAtStep) throw std::runtime_error("valve driver fault");
    y_ = a * y_ + b * std::clamp(u, -1.0, 2.0);
    return y_;
  }
  Status sample() override {
    if (samples++ == failSampleAt) return Error{"device lost"};
    return {};
  }
  SafeStop makeSafe() override {
    ++safeCalls;
    return {};
  }

 private:
  double ts_ = 0.01;
  double y_ = 0.0;
};

}  // namespace airmotor::test
