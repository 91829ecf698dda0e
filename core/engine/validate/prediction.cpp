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

}  // namespace airmotor
