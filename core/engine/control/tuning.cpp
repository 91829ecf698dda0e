#include "control/tuning.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/numbers.h"

namespace airmotor {

namespace {

// Minimum of f on [a, b] by golden-section search; returns the abscissa.
template <typename F>
double goldenSection(F f, double a, double b, int iterations = 60) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < iterations; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return fc < fd ? c : d;
}

// The FOPDT fit's error for given theta and tau; K in closed form (returned through `gain`).
double fopdtSse(const Eigen::VectorXd& y, double ts, double du, double theta, double tau,
                double& gain) {
  const double y0 = y(0);
  double sff = 0.0, sfy = 0.0;
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * ts - theta;
    const double f = t > 0.0 ? du * (1.0 - std::exp(-t / tau)) : 0.0;
    sff += f * f;
    sfy += f * (y(k) - y0);
  }
  gain = sff > 0.0 ? sfy / sff : 0.0;
  double sse = 0.0;
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * ts - theta;
    const double f = t > 0.0 ? du * (1.0 - std::exp(-t / tau)) : 0.0;
    const double e = y(k) - y0 - gain * f;
    sse += e * e;
  }
  return sse;
}

// For a given theta: the best tau (golden section on log tau) and its SSE.
double bestTau(const Eigen::VectorXd& y, double ts, double du, double theta, double& tau) {
  const double span = static_cast<double>(y.size()) * ts;
  double gain = 0.0;
  const double logTau =
      goldenSection([&](double lt) { return fopdtSse(y, ts, du, theta, std::exp(lt), gain); },
                    std::log(0.05 * ts), std::log(20.0 * span));
  tau = std::exp(logTau);
  return fopdtSse(y, ts, du, theta, tau, gain);
}

// One closed-loop step on a fresh plant: ITAE and overshoot (inf when the loop fails).
struct LoopScore {
  double itae = kInf;
  double overshoot = kInf;
};

LoopScore scoreLoop(const std::function<Result<std::unique_ptr<Plant>>()>& makePlant,
                    const TuningRequest& request, const PiGains& gains, std::stop_token stop) {
  Result<std::unique_ptr<Plant>> plant = makePlant();
  if (!plant) return {};
  (*plant)->reset(request.seed);
  const PiOptions options =
      loopPiOptions(**plant, gains.kp, gains.ki, request.limits, request.antiWindup, request.tt);
  if (!options.validate().empty()) return {};
  PiController pi(options);
  ClosedLoopOptions o;
  const double r = request.setpoint, from = request.from;
  const bool fromRest = std::isnan(from);
  o.duration = fromRest ? request.duration : 2.0 * request.duration;
  o.setpoint = [=](double t) { return fromRest || t >= request.duration ? r : from; };
  const ClosedLoopRun run = runClosedLoop(**plant, pi, o, stop);
  if (run.loop.end != LoopEnd::Completed) return {};
  if (fromRest)
    return std::isfinite(run.metrics.itae)
               ? LoopScore{run.metrics.itae, run.metrics.overshootPercent}
               : LoopScore{};
  // The step from `from`, time from the step on.
  const Eigen::Index k =
      std::min<Eigen::Index>(std::llround(request.duration / (*plant)->ts()), run.y.size() - 1);
  const Eigen::Index n = run.y.size() - k;
  const StepMetrics m = stepMetrics(run.r.tail(n), run.y.tail(n), run.u.tail(n), run.uUnsat.tail(n),
                                    (*plant)->ts(), 0);
  if (!std::isfinite(m.itae)) return {};
  return {m.itae, m.overshootPercent};
}

// y over `seconds` of constant input u on a fresh plant after `before` held at uBefore (0 s: none).
Result<Eigen::VectorXd> holdResponse(
    const std::function<Result<std::unique_ptr<Plant>>()>& makePlant, std::uint64_t seed,
    double uBefore, double before, double u, double seconds, std::stop_token stop) {
  Result<std::unique_ptr<Plant>> made = makePlant();
  if (!made) return made.error();
  Plant& plant = **made;
  plant.reset(seed);
  const double ts = plant.ts();
  const auto first = static_cast<Eigen::Index>(std::llround(before / ts));
  const auto second = std::max<Eigen::Index>(2, std::llround(seconds / ts));
  Eigen::VectorXd y(first + second);
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    if (stop.stop_requested()) return Error{"Tuning was cancelled."};
    y(k) = plant.measure();
    plant.step(k < first ? uBefore : u);
  }
  plant.makeSafe();
  if (!y.allFinite()) return Error{"The plant's output is not finite in the step test."};
  return y;
}

double settledMean(const Eigen::VectorXd& y, Eigen::Index end) {
  const Eigen::Index n = std::max<Eigen::Index>(1, end / 5);
  return y.segment(end - n, n).mean();
}

std::string format(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

Result<Fopdt> fitFopdt(const Eigen::VectorXd& y, double ts, double du) {
  if (y.size() < 4) return Error{"The step response needs at least 4 samples."};
  if (!(ts > 0.0)) return Error{"The step response needs a positive sample time."};
  if (du == 0.0 || !std::isfinite(du)) return Error{"The input step must be finite and nonzero."};
  if (!y.allFinite()) return Error{"The step response is not finite."};
  // theta on the sample grid up to half the record, then refined between its neighbours.
  const Eigen::Index maxLag = y.size() / 2;
  const Eigen::Index stride = std::max<Eigen::Index>(1, maxLag / 200);  // <= ~200 candidates
  double best = kInf, bestTheta = 0.0;
  for (Eigen::Index j = 0; j <= maxLag; j += stride) {
    double tau = 0.0;
    const double theta = static_cast<double>(j) * ts;
    const double sse = bestTau(y, ts, du, theta, tau);
    if (sse < best) {
      best = sse;
      bestTheta = theta;
    }
  }
  const double theta = goldenSection(
      [&](double th) {
        double tau = 0.0;
        return bestTau(y, ts, du, th, tau);
      },
      std::max(0.0, bestTheta - static_cast<double>(stride) * ts),
      bestTheta + static_cast<double>(stride) * ts, 40);
  Fopdt m;
  m.deadTime = theta;
  const double sse = bestTau(y, ts, du, theta, m.timeConstant);
  fopdtSse(y, ts, du, theta, m.timeConstant, m.gain);
  m.rmse = std::sqrt(sse / static_cast<double>(y.size()));
  return m;
}

PiGains simcPi(const Fopdt& model, double tauC, double ts) {
  const double theta = model.deadTime + 0.5 * std::max(ts, 0.0);
  double tc = tauC > 0.0 ? tauC : theta;
  if (tc <= 0.0) tc = 1e-3 * model.timeConstant;  // continuous and delay-free: not tight
  const double kc = model.timeConstant / (model.gain * (tc + theta));
  const double ti = std::min(model.timeConstant, 4.0 * (tc + theta));
  return {kc, kc / ti};
}

Result<LoopMargins> piMargins(const Fopdt& model, const PiGains& gains, double ts) {
  const double tau = model.timeConstant;
  const double theta = model.deadTime + 0.5 * std::max(ts, 0.0);
  if (!(std::isfinite(model.gain) && std::isfinite(tau) && tau > 0.0 && std::isfinite(theta) &&
        theta >= 0.0))
    return Error{"The margins need a finite first-order model with a positive time constant."};
  const double a = gains.kp * model.gain, b = gains.ki * model.gain;
  if (!(std::isfinite(a) && std::isfinite(b)) || !(a > 0.0) || b < 0.0)
    return Error{"The gains Kp " + format(gains.kp) + ", Ki " + format(gains.ki) +
                 " do not oppose the plant's gain " + format(model.gain) +
                 ": the loop feeds back positively and has no margins."};
  const auto magnitude = [&](double w) {
    return std::sqrt(a * a + b * b / (w * w)) / std::sqrt(1.0 + w * w * tau * tau);
  };
  const auto phase = [&](double w) {  // rad
    return -std::atan2(b, a * w) - std::atan(w * tau) - w * theta;
  };
  // The root of a continuous f on [lo, hi] (f(lo) > 0 >= f(hi)) by bisection on log w.
  const auto bisect = [](const auto& f, double lo, double hi) {
    for (int i = 0; i < 200 && hi / lo > 1.0 + 1e-15; ++i) {
      const double mid = std::sqrt(lo * hi);
      (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  };
  LoopMargins m;
  const double slowest = tau + theta;
  const double fastest = theta > 0.0 ? std::min(tau, theta) : tau;
  // Gain crossover: |L| falls from a (or +inf with integral action) at w -> 0 to 0.
  const auto aboveOne = [&](double w) { return magnitude(w) - 1.0; };
  double lo = 1e-9 / slowest, hi = 1e9 / fastest;
  if (aboveOne(lo) <= 0.0) {
    m.crossoverFrequency = 0.0;  // |L| < 1 at every frequency
    m.phaseMargin = std::numeric_limits<double>::infinity();
  } else {
    m.crossoverFrequency = bisect(aboveOne, lo, hi);
    m.phaseMargin = 180.0 + phase(m.crossoverFrequency) * 180.0 / std::numbers::pi;
  }
  // Phase crossover: the first frequency on the grid where arg L passes -180 deg.
  const auto abovePi = [&](double w) { return phase(w) + std::numbers::pi; };
  m.phaseCrossoverFrequency = std::numeric_limits<double>::infinity();
  m.gainMargin = std::numeric_limits<double>::infinity();
  const double step = std::pow(10.0, 1.0 / 200.0);
  for (double w = lo; w < hi; w *= step) {
    if (abovePi(w) > 0.0 && abovePi(w * step) <= 0.0) {
      m.phaseCrossoverFrequency = bisect(abovePi, w, w * step);
      m.gainMargin = 1.0 / magnitude(m.phaseCrossoverFrequency);
      break;
    }
  }
  return m;
}

const char* tuningMethodName(TuningMethod method) {
  return method == TuningMethod::Itae ? "itae" : "simc";
}

std::optional<TuningMethod> parseTuningMethod(const std::string& name) {
  if (name == "simc") return TuningMethod::Simc;
  if (name == "itae") return TuningMethod::Itae;
  return std::nullopt;
}

Result<TuningResult> suggestPiGains(
    const std::function<Result<std::unique_ptr<Plant>>()>& makePlant, const TuningRequest& request,
    std::stop_token stop) {
  const double lo = request.limits.min, hi = request.limits.max;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    return Error{"Tuning needs a finite actuator range with min < max."};
  if (!(request.duration > 0.0)) return Error{"Tuning needs a positive duration."};
  Result<std::unique_ptr<Plant>> probe = makePlant();
  if (!probe) return probe.error();
  const double ts = (*probe)->ts();
  const SignalInfo out = (*probe)->output();
  const double rest = std::clamp((*probe)->safeInput(), lo, hi);
  TuningResult result;
  result.ts = ts;

  // 1. The static map on 9 levels from the rest end of the range to the other: where does the
  //    settled output meet the setpoint?
  constexpr int kLevels = 9;
  const bool restAtLow = std::abs(rest - lo) <= std::abs(rest - hi);
  std::array<double, kLevels> levels{}, settled{};
  for (int i = 0; i < kLevels; ++i) {
    const double share = static_cast<double>(i) / (kLevels - 1);
    levels[static_cast<std::size_t>(i)] =
        restAtLow ? lo + share * (hi - lo) : hi - share * (hi - lo);
    Result<Eigen::VectorXd> y =
        holdResponse(makePlant, request.seed, 0.0, 0.0, levels[static_cast<std::size_t>(i)],
                     request.duration, stop);
    if (!y) return y.error();
    ++result.evaluations;
    settled[static_cast<std::size_t>(i)] = settledMean(*y, y->size());
  }
  bool found = false;
  for (int i = 0; i + 1 < kLevels && !found; ++i) {
    const double y0 = settled[static_cast<std::size_t>(i)],
                 y1 = settled[static_cast<std::size_t>(i + 1)];
    if ((y0 - request.setpoint) * (y1 - request.setpoint) <= 0.0 && y0 != y1) {
      const double u0 = levels[static_cast<std::size_t>(i)],
                   u1 = levels[static_cast<std::size_t>(i + 1)];
      result.operatingInput = u0 + (request.setpoint - y0) / (y1 - y0) * (u1 - u0);
      found = true;
    }
  }
  if (!found) {
    const auto [mn, mx] = std::minmax_element(settled.begin(), settled.end());
    const double span = std::max(std::abs(out.max - out.min), 1e-12);
    if (*mx - *mn <= 1e-3 * span)
      return Error{"The output does not move anywhere within the limits " + format(lo) + " .. " +
                   format(hi) + " (it settles at " + format(*mn) + " " + out.unit +
                   " at every input): the limit lies below the plant's breakaway or inside its "
                   "dead band. Widen the limit."};
    return Error{"The setpoint " + format(request.setpoint) + " " + out.unit +
                 " cannot be reached within the limits " + format(lo) + " .. " + format(hi) +
                 ": the settled output spans " + format(*mn) + " .. " + format(*mx) + " " +
                 out.unit + "."};
  }

  // 2. An open-loop step across the operating input, fitted by an FOPDT, gives SIMC gains.
  const double delta = 0.1 * (hi - lo);
  const double ua = std::max(lo, result.operatingInput - delta);
  const double ub = std::min(hi, result.operatingInput + delta);
  Result<Eigen::VectorXd> step =
      holdResponse(makePlant, request.seed, ua, request.duration, ub, request.duration, stop);
  if (!step) return step.error();
  ++result.evaluations;
  const auto before = static_cast<Eigen::Index>(std::llround(request.duration / ts));
  Eigen::VectorXd response = step->tail(step->size() - before);  // from the step on
  response(0) = settledMean(*step, before);
  Result<Fopdt> model = fitFopdt(response, ts, ub - ua);
  if (!model) return model.error();
  result.model = *model;
  const double range = std::max(std::abs(out.max - out.min), 1e-12);
  if (!(std::abs(model->gain * (ub - ua)) > 1e-3 * range) || !std::isfinite(model->gain))
    return Error{"The step test from " + format(ua) + " to " + format(ub) +
                 " shows no response of the output: no gains can be suggested."};
  result.gains = simcPi(*model, request.tauC, ts);
  LoopScore score = scoreLoop(makePlant, request, result.gains, stop);
  ++result.evaluations;

  // 3. ITAE: Nelder-Mead on (log |Kp|, log |Ki|) from SIMC, overshoot above the bound
  //    penalised (each percent costs as much as SIMC's whole ITAE).
  if (request.method == TuningMethod::Itae) {
    const double sign = result.gains.kp < 0.0 ? -1.0 : 1.0;
    const double penalty = std::isfinite(score.itae) && score.itae > 0.0 ? score.itae : 1.0;
    auto gainsAt = [&](const Eigen::Vector2d& x) {
      return PiGains{sign * std::exp(x(0)), sign * std::exp(x(1))};
    };
    PiGains best = result.gains;
    LoopScore bestScore = score;
    auto objective = [&](const Eigen::Vector2d& x) {
      const PiGains g = gainsAt(x);
      const LoopScore s = scoreLoop(makePlant, request, g, stop);
      ++result.evaluations;
      if (!std::isfinite(s.itae)) return kInf;
      const bool feasible = s.overshoot <= request.overshootMax;
      const bool bestFeasible = bestScore.overshoot <= request.overshootMax;
      if ((feasible && (!bestFeasible || s.itae < bestScore.itae)) ||
          (!feasible && !bestFeasible && s.overshoot < bestScore.overshoot)) {
        best = g;
        bestScore = s;
      }
      return s.itae + penalty * std::max(0.0, s.overshoot - request.overshootMax);
    };
    std::array<Eigen::Vector2d, 3> simplex;
    simplex[0] = {std::log(std::abs(result.gains.kp)), std::log(std::abs(result.gains.ki))};
    simplex[1] = simplex[0] + Eigen::Vector2d(std::log(2.0), 0.0);
    simplex[2] = simplex[0] + Eigen::Vector2d(0.0, std::log(2.0));
    std::array<double, 3> f{};
    for (int i = 0; i < 3; ++i)
      f[static_cast<std::size_t>(i)] = objective(simplex[static_cast<std::size_t>(i)]);
    while (result.evaluations < request.maxEvaluations) {
      if (stop.stop_requested()) return Error{"Tuning was cancelled."};
      std::array<int, 3> order{0, 1, 2};
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return f[static_cast<std::size_t>(a)] < f[static_cast<std::size_t>(b)];
      });
      const auto b = static_cast<std::size_t>(order[0]), m = static_cast<std::size_t>(order[1]),
                 w = static_cast<std::size_t>(order[2]);
      if ((simplex[w] - simplex[b]).norm() < 1e-3 && (simplex[m] - simplex[b]).norm() < 1e-3) break;
      const Eigen::Vector2d centre = 0.5 * (simplex[b] + simplex[m]);
      const Eigen::Vector2d reflected = centre + (centre - simplex[w]);
      const double fr = objective(reflected);
      if (fr < f[b]) {
        const Eigen::Vector2d expanded = centre + 2.0 * (centre - simplex[w]);
        const double fe = objective(expanded);
        if (fe < fr) {
          simplex[w] = expanded;
          f[w] = fe;
        } else {
          simplex[w] = reflected;
          f[w] = fr;
        }
      } else if (fr < f[m]) {
        simplex[w] = reflected;
        f[w] = fr;
      } else {
        const Eigen::Vector2d contracted = centre + 0.5 * (simplex[w] - centre);
        const double fc = objective(contracted);
        if (fc < f[w]) {
          simplex[w] = contracted;
          f[w] = fc;
        } else {  // shrink towards the best
          for (std::size_t i : {m, w}) {
            simplex[i] = simplex[b] + 0.5 * (simplex[i] - simplex[b]);
            f[i] = objective(simplex[i]);
          }
        }
      }
    }
    result.gains = best;
    score = bestScore;
  }
  if (stop.stop_requested()) return Error{"Tuning was cancelled."};
  result.itae = score.itae;
  result.overshootPercent = score.overshoot;
  std::ostringstream s;
  s.precision(4);
  s << (request.method == TuningMethod::Itae ? "ITAE-optimal" : "SIMC")
    << " PI: Kp = " << result.gains.kp << ", Ki = " << result.gains.ki
    << " (FOPDT K = " << model->gain << " " << out.unit
    << " per input unit, tau = " << model->timeConstant << " s, theta = " << model->deadTime
    << " s around u = " << result.operatingInput << "); step "
    << (std::isnan(request.from) ? std::string() : "from " + format(request.from) + " ") << "to "
    << request.setpoint << " " << out.unit << ": overshoot " << result.overshootPercent
    << " %, ITAE " << result.itae << ".";
  result.summary = s.str();
  return result;
}

Result<GainPreview> previewPiGains(const std::function<Result<std::unique_ptr<Plant>>()>& makePlant,
                                   const TuningRequest& request, const PiGains& gains,
                                   const Fopdt& model, double ts, std::stop_token stop) {
  if (!(request.duration > 0.0)) return Error{"The preview needs a positive duration."};
  Result<std::unique_ptr<Plant>> made = makePlant();
  if (!made) return made.error();
  Plant& plant = **made;
  plant.reset(request.seed);
  const PiOptions options =
      loopPiOptions(plant, gains.kp, gains.ki, request.limits, request.antiWindup, request.tt);
  if (std::string e = options.validate(); !e.empty()) return Error{"The preview's PI: " + e};
  PiController pi(options);
  ClosedLoopOptions o;
  o.duration = request.duration;
  const double r = request.setpoint;
  o.setpoint = [r](double) { return r; };
  GainPreview p;
  p.gains = gains;
  p.run = runClosedLoop(plant, pi, o, stop);
  if (p.run.loop.end == LoopEnd::Cancelled) return Error{"The preview was cancelled."};
  if (p.run.loop.end != LoopEnd::Completed) return Error{"The preview's loop failed."};
  p.margins = piMargins(model, gains, ts);
  const StepMetrics& m = p.run.metrics;
  p.neverMoved = std::isfinite(m.peakResponsePercent) && m.peakResponsePercent < 10.0 &&
                 m.timeSaturated > 0.5 * request.duration;
  p.smallMargins = p.margins && (p.margins->gainMargin < 1.7 || p.margins->phaseMargin < 30.0);
  p.unsettled = !std::isfinite(m.settlingTime);
  if (p.neverMoved)
    p.warnings.push_back(
        "the actuator sits at its limit and the output hardly moves: the limit "
        "lies below the plant's breakaway or inside its dead band");
  for (std::string& v : stepVerdicts(m))
    p.warnings.push_back(std::move(v));
  if (p.smallMargins)
    p.warnings.push_back("small stability margins (gain margin " +
                         roundedNumber(p.margins->gainMargin, 3) + ", phase margin " +
                         roundedNumber(p.margins->phaseMargin, 3) +
                         " deg): the loop is close to oscillating");
  if (p.unsettled)
    p.warnings.push_back("does not settle within the " + roundedNumber(request.duration, 3) +
                         " s of the run");
  return p;
}

}  // namespace airmotor
