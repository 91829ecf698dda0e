#include "validate/prediction.h"

#include <algorithm>
#include <charconv>
#include <memory>

#include "model/narx.h"

namespace airmotor {

std::string horizonName(int horizon) {
  return horizon == kFreeRunHorizon ? "mpo" : std::to_string(horizon);
}

Result<std::vector<int>> parseHorizons(const std::string& text) {
  std::vector<int> horizons;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    int h = 0;
    if (item == "mpo") {
      h = kFreeRunHorizon;
    } else {
      const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), h);
      if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || h < 1)
        return Error{"horizon '" + item + "' is neither a positive whole number of samples nor " +
                     "'mpo' (the free run)"};
    }
    if (std::find(horizons.begin(), horizons.end(), h) != horizons.end())
      return Error{"horizon '" + item + "' is given twice"};
    horizons.push_back(h);
    if (end == text.size()) break;
    begin = end + 1;
  }
  return horizons;
}

namespace {

// The runs predictAhead makes on a record of n samples and a model of `lags` initial
// conditions: one from every sample s >= first, step j of it predicting y(s + j) at horizon j,
// and from the first start at every horizon of at least j too (the runs that would start
// earlier start there).
struct AheadPlan {
  Eigen::Index first = 0;           // where every run may start
  std::vector<Eigen::Index> steps;  // each horizon's samples ahead (the free run: the record's)
  Eigen::Index longest = 0;         // how far the first start runs
  Eigen::Index longestLater = 0;    // how far the later ones do: a longer horizon's predictions
                                    // all come from the first start

  // The length of the run from start s on a record of n samples (0: no run).
  Eigen::Index run(Eigen::Index s, Eigen::Index n) const {
    return std::min(s == first ? longest : longestLater, n - 1 - s);
  }
  // Whether step j of the run from s is horizon c's prediction.
  bool takes(std::size_t c, Eigen::Index s, Eigen::Index j) const {
    return steps[c] == j || (s == first && j < steps[c]);
  }
};

Result<AheadPlan> planAhead(const std::vector<int>& horizons, Eigen::Index n, Eigen::Index lags) {
  for (int h : horizons)
    if (h < 0) return Error{"horizon " + std::to_string(h) + " is negative"};
  AheadPlan plan;
  plan.first = std::max<Eigen::Index>(lags - 1, 0);
  // The free run is every horizon at or past the record's length.
  const Eigen::Index whole = std::max<Eigen::Index>(n - plan.first, 1);
  for (int h : horizons)
    plan.steps.push_back(h == kFreeRunHorizon ? whole : std::min<Eigen::Index>(h, whole));
  for (Eigen::Index k : plan.steps) {
    plan.longest = std::max(plan.longest, k);
    if (k < whole) plan.longestLater = std::max(plan.longestLater, k);
  }
  return plan;
}

}  // namespace

Result<Eigen::MatrixXd> predictAhead(const Model& model, const TimeSeries& data,
                                     const std::vector<int>& horizons) {
  const Eigen::Index n = data.size(), lags = model.structure().maxLag();
  Result<AheadPlan> plan = planAhead(horizons, n, lags);
  if (!plan) return plan.error();
  if (std::string e = checkNarxData(model.structure(), model.normalisation(), data); !e.empty())
    return Error{e};

  Eigen::MatrixXd out(n, Eigen::Index(horizons.size()));
  const Eigen::VectorXd& y = data.y();
  for (Eigen::Index c = 0; c < out.cols(); ++c)
    out.col(c).head(std::min(lags, n)) = y.head(std::min(lags, n));
  if (lags >= n || plan->longest == 0) return out;

  // Row k: the inputs at sample k, contiguous for step().
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows =
      data.inputMatrix();
  std::unique_ptr<ModelStepper> stepper = model.stepper();
  for (Eigen::Index s = plan->first; s < n - 1; ++s) {
    stepper->reset(data, s);
    const Eigen::Index run = plan->run(s, n);
    if (run == 0) break;
    for (Eigen::Index j = 1; j <= run; ++j) {
      const Eigen::Index t = s + j;
      const double yt = stepper->step(rows.row(t - 1).data(), rows.row(t).data());
      for (std::size_t c = 0; c < plan->steps.size(); ++c)
        if (plan->takes(c, s, j)) out(t, Eigen::Index(c)) = yt;
    }
  }
  return out;
}

Result<Eigen::MatrixXd> predictAhead(const Model& model, const RecordSet& data,
                                     const std::vector<int>& horizons) {
  if (data.size() == 1) return predictAhead(model, data.front(), horizons);
  Eigen::MatrixXd out(data.samples(), Eigen::Index(horizons.size()));
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    Result<Eigen::MatrixXd> part = predictAhead(model, data[i].data, horizons);
    if (!part) return Error{data.label(i) + ": " + part.message()};
    out.middleRows(at, part->rows()) = *part;
    at += part->rows();
  }
  return out;
}

namespace {

// predictAhead(MimoModel) on one record: out[i] is output i's matrix.
Result<std::vector<Eigen::MatrixXd>> predictAheadOne(const MimoModel& model, const TimeSeries& data,
                                                     const std::vector<int>& horizons) {
  const Eigen::Index n = data.size(), lags = model.maxLag();
  Result<AheadPlan> plan = planAhead(horizons, n, lags);
  if (!plan) return plan.error();
  const int p = model.outputCount();
  std::vector<TimeSeries> parts;
  for (int i = 0; i < p; ++i) {
    Result<TimeSeries> part = model.memberData(data, i);
    if (!part) return part.error();
    const Model& m = model.member(i);
    if (std::string e = checkNarxData(m.structure(), m.normalisation(), *part); !e.empty())
      return Error{"output " + data.outputs()[std::size_t(i)].name + ": " + e};
    parts.push_back(std::move(part).value());
  }
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Rows y = data.outputMatrix();
  const Rows u = data.inputMatrix();
  std::vector<Eigen::MatrixXd> out(std::size_t(p),
                                   Eigen::MatrixXd(n, Eigen::Index(horizons.size())));
  for (int i = 0; i < p; ++i)
    for (Eigen::Index c = 0; c < Eigen::Index(horizons.size()); ++c)
      out[std::size_t(i)].col(c).head(std::min(lags, n)) = y.col(i).head(std::min(lags, n));
  if (lags >= n || plan->longest == 0) return out;
  std::vector<std::unique_ptr<ModelStepper>> steppers;
  for (int i = 0; i < p; ++i)
    steppers.push_back(model.member(i).stepper());
  std::vector<double> in(std::size_t(model.inputCount() + p - 1));
  Eigen::VectorXd now(p), next(p);
  for (Eigen::Index s = plan->first; s < n - 1; ++s) {
    for (int i = 0; i < p; ++i)
      steppers[std::size_t(i)]->reset(parts[std::size_t(i)], s);
    const Eigen::Index run = plan->run(s, n);
    if (run == 0) break;
    now = y.row(s).transpose();  // the outputs of the run's last sample: measured at its start
    for (Eigen::Index j = 1; j <= run; ++j) {
      const Eigen::Index t = s + j;
      for (int i = 0; i < p; ++i) {
        model.memberInputs(i, u.row(t - 1).data(), now.data(), in.data());
        next(i) = steppers[std::size_t(i)]->step(in.data());  // nk >= 1
      }
      now = next;
      for (std::size_t c = 0; c < plan->steps.size(); ++c)
        if (plan->takes(c, s, j))
          for (int i = 0; i < p; ++i)
            out[std::size_t(i)](t, Eigen::Index(c)) = next(i);
    }
  }
  return out;
}

}  // namespace

Result<std::vector<Eigen::MatrixXd>> predictAhead(const MimoModel& model, const RecordSet& data,
                                                  const std::vector<int>& horizons) {
  std::vector<Eigen::MatrixXd> out(std::size_t(model.outputCount()),
                                   Eigen::MatrixXd(data.samples(), Eigen::Index(horizons.size())));
  Eigen::Index at = 0;
  for (std::size_t r = 0; r < data.size(); ++r) {
    Result<std::vector<Eigen::MatrixXd>> part = predictAheadOne(model, data[r].data, horizons);
    if (!part)
      return Error{data.size() == 1 ? part.message() : data.label(r) + ": " + part.message()};
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i].middleRows(at, (*part)[i].rows()) = (*part)[i];
    at += data[r].data.size();
  }
  return out;
}

}  // namespace airmotor
