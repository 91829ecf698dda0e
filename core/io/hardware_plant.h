#pragma once

#include <memory>
#include <string>

#include "io/backend.h"
#include "io/rig_profile.h"
#include "plant/plant.h"

namespace airmotor {

/// A rig behind a Backend as a Plant, for the real-time runner (runSampleLoop with realtime):
/// sample() reads the device at each sample time, step(u) writes u (clamped to the profile's
/// input range) and returns at once -- y(k+1) is read at the next sample time -- and makeSafe()
/// writes the profile's safe value. A failed write throws std::runtime_error with the backend's
/// message, which ends the run (the loop then makes the plant safe); a failed read ends it
/// through sample(). Nothing here sleeps: pacing is the runner's.
class HardwarePlant : public Plant {
 public:
  /// Takes an opened backend (or opens it: fails with its message).
  static Result<std::unique_ptr<HardwarePlant>> open(std::unique_ptr<Backend> backend,
                                                     RigProfile profile);
  ~HardwarePlant() override;

  std::string name() const override { return backend_->uri(); }
  double ts() const override { return ts_; }
  /// Any positive sample time (the device is polled by the runner).
  Status setTs(double ts) override;
  SignalInfo input() const override { return profile_.input; }
  SignalInfo output() const override { return profile_.output; }
  double safeInput() const override { return profile_.safeInput; }
  /// Hardware has no reset: the actuator goes to its safe value and the reading is refreshed.
  void reset(std::uint64_t seed) override;
  Status sample() override;
  double measure() const override { return y_; }
  double step(double u) override;
  /// Writes the safe value (the backend reconnects once when the connection was lost) and says
  /// what happened.
  SafeStop makeSafe() override;

  const Backend& backend() const { return *backend_; }
  const RigProfile& profile() const { return profile_; }

 private:
  HardwarePlant(std::unique_ptr<Backend> backend, RigProfile profile);

  std::unique_ptr<Backend> backend_;
  RigProfile profile_;
  double ts_;
  double y_ = 0.0;
};

}  // namespace airmotor
