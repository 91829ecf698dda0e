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

Result<Eigen::MatrixXd> predictAhead(const Model& model, const TimeSeries& data,
                                     const std::vector<int>& horizons) {
  for (int h : horizons)
    if (h < 0) return Error{"horizon " + std::to_string(h) + " is negative"};
  if (std::string e = checkNarxData(model.structure(), model.normalisation(), data); !e.empty())
    return Error{e};
  const Eigen::Index n = data.size(), lags = model.structure().maxLag();
  const Eigen::Index first = std::max<Eigen::Index>(lags - 1, 0);  // where every run may start
  // The free run is every horizon at or past the record's length.
  const Eigen::Index whole = std::max<Eigen::Index>(n - first, 1);
  std::vector<Eigen::Index> steps;
  for (int h : horizons)
    steps.push_back(h == kFreeRunHorizon ? whole : std::min<Eigen::Index>(h, whole));
  // The first start runs for the longest horizon; the later ones only for the longest of those
  // shorter than the record (a longer one's predictions all come from the first start).
  Eigen::Index longest = 0, longestLater = 0;
  for (Eigen::Index k : steps) {
    longest = std::max(longest, k);
    if (k < whole) longestLater = std::max(longestLater, k);
  }

  Eigen::MatrixXd out(n, Eigen::Index(horizons.size()));
  const Eigen::VectorXd& y = data.y();
  for (Eigen::Index c = 0; c < out.cols(); ++c)
    out.col(c).head(std::min(lags, n)) = y.head(std::min(lags, n));
  if (lags >= n || longest == 0) return out;

  // Row k: the inputs at sample k, contiguous for step().
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows =
      data.inputMatrix();
  std::unique_ptr<ModelStepper> stepper = model.stepper();
  // From start s, step j predicts y(s + j) at horizon j; from the first start, at every horizon
  // of at least j too (the runs that would start earlier start there).
  for (Eigen::Index s = first; s < n - 1; ++s) {
    stepper->reset(data, s);
    const Eigen::Index run = std::min(s == first ? longest : longestLater, n - 1 - s);
    if (run == 0) break;
    for (Eigen::Index j = 1; j <= run; ++j) {
      const Eigen::Index t = s + j;
      const double yt = stepper->step(rows.row(t - 1).data(), rows.row(t).data());
      for (std::size_t c = 0; c < steps.size(); ++c)
        if (steps[c] == j || (s == first && j < steps[c])) out(t, Eigen::Index(c)) = yt;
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
  for (int h : horizons)
    if (h < 0) return Error{"horizon " + std::to_string(h) + " is negative"};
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
  const Eigen::Index n = data.size(), lags = model.maxLag();
  const Eigen::Index first = std::max<Eigen::Index>(lags - 1, 0);
  const Eigen::Index whole = std::max<Eigen::Index>(n - first, 1);
  std::vector<Eigen::Index> steps;
  for (int h : horizons)
    steps.push_back(h == kFreeRunHorizon ? whole : std::min<Eigen::Index>(h, whole));
  Eigen::Index longest = 0, longestLater = 0;
  for (Eigen::Index k : steps) {
    longest = std::max(longest, k);
    if (k < whole) longestLater = std::max(longestLater, k);
  }
  const Eigen::MatrixXd y = data.outputMatrix();
  const Eigen::MatrixXd u = data.inputMatrix();
  std::vector<Eigen::MatrixXd> out(std::size_t(p),
                                   Eigen::MatrixXd(n, Eigen::Index(horizons.size())));
  for (int i = 0; i < p; ++i)
    for (Eigen::Index c = 0; c < Eigen::Index(horizons.size()); ++c)
      out[std::size_t(i)].col(c).head(std::min(lags, n)) = y.col(i).head(std::min(lags, n));
  if (lags >= n || longest == 0) return out;
  std::vector<std::unique_ptr<ModelStepper>> steppers;
  for (int i = 0; i < p; ++i)
    steppers.push_back(model.member(i).stepper());
  std::vector<double> in(std::size_t(model.inputCount() + p - 1));
  Eigen::VectorXd now(p), next(p);
  for (Eigen::Index s = first; s < n - 1; ++s) {
    for (int i = 0; i < p; ++i)
      steppers[std::size_t(i)]->reset(parts[std::size_t(i)], s);
    const Eigen::Index run = std::min(s == first ? longest : longestLater, n - 1 - s);
    if (run == 0) break;
    now = y.row(s).transpose();  // the outputs of the run's last sample: measured at its start
    for (Eigen::Index j = 1; j <= run; ++j) {
      const Eigen::Index t = s + j;
      for (int i = 0; i < p; ++i) {
        std::size_t c = 0;
        for (int k = 0; k < model.inputCount(); ++k)
          in[c++] = u(t - 1, k);
        for (int l = 0; l < p; ++l)
          if (l != i) in[c++] = now(l);
        next(i) = steppers[std::size_t(i)]->step(in.data());  // nk >= 1
      }
      now = next;
      for (std::size_t c = 0; c < steps.size(); ++c)
        if (steps[c] == j || (s == first && j < steps[c]))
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
