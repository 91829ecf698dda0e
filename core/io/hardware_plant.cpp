#include "io/hardware_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace airmotor {

namespace {

// "0 counts": the profile's safe input and its unit, for messages.
std::string safeValueText(const RigProfile& profile) {
  std::ostringstream s;
  s << profile.safeInput;
  if (!profile.input.unit.empty()) s << ' ' << profile.input.unit;
  return s.str();
}

}  // namespace

Result<std::unique_ptr<HardwarePlant>> HardwarePlant::open(std::unique_ptr<Backend> backend,
                                                           RigProfile profile) {
  if (std::string e = profile.validate(); !e.empty())
    return Error{"rig profile '" + profile.name + "': " + e};
  if (!backend->isOpen()) {
    if (Status st = backend->open(); !st) return Error{st.message()};
  }
  std::unique_ptr<HardwarePlant> plant(new HardwarePlant(std::move(backend), std::move(profile)));
  if (Status st = plant->sample(); !st) return Error{st.message()};
  return plant;
}

HardwarePlant::HardwarePlant(std::unique_ptr<Backend> backend, RigProfile profile)
    : backend_(std::move(backend)), profile_(std::move(profile)), ts_(profile_.ts) {}

HardwarePlant::~HardwarePlant() {
  backend_->close();
}

Status HardwarePlant::setTs(double ts) {
  if (!(ts > 0.0) || !std::isfinite(ts))
    return Error{"the sample time must be positive, got " + std::to_string(ts)};
  ts_ = ts;
  return {};
}

void HardwarePlant::reset(std::uint64_t) {
  (void)backend_->safe();
  (void)sample();
}

Status HardwarePlant::sample() {
  Result<double> y = backend_->read();
  if (!y) return y.error();
  y_ = *y;
  return {};
}

double HardwarePlant::step(double u) {
  const double applied =
      std::clamp(std::isfinite(u) ? u : profile_.safeInput, profile_.input.min, profile_.input.max);
  if (Status st = backend_->write(applied); !st) throw std::runtime_error(st.message());
  return y_;
}

SafeStop HardwarePlant::makeSafe() {
  const std::int64_t reconnects = backend_->stats().reconnects;
  const Status st = backend_->safe();
  const std::string value = safeValueText(profile_);
  if (!st)
    return {SafeStop::Outcome::Failed,
            "the device did not confirm the safe value " + value + " (" + st.message() +
                "); only its own watchdog is sure to stop the actuator now"};
  const bool again = backend_->stats().reconnects > reconnects;
  return {SafeStop::Outcome::Written,
          "the actuator was set to its safe value " + value +
              (again ? " after connecting to " + backend_->uri() + " again" : "")};
}

}  // namespace airmotor
