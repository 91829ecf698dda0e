#include "train/mimo_fit.h"

#include <chrono>
#include <optional>
#include <utility>

namespace airmotor {

Result<MimoFitResult> fitMimo(const RecordSet& estimation, const RecordSet* validation,
                              const FitOptions& options, const ProgressCallback& progress,
                              std::stop_token stop) {
  const auto begin = std::chrono::steady_clock::now();
  if (estimation.empty()) return Error{"the estimation data has no record"};
  const auto outputs = static_cast<int>(estimation.front().outputs().size());
  const auto inputs = static_cast<int>(estimation.front().inputs().size());
  if (outputs < 2) return Error{"a model of several outputs needs at least two output channels"};
  if (options.structure.nk < 1)
    return Error{
        "several outputs need nk >= 1: another output's y(k) is not known when y(k) is "
        "predicted"};
  MimoFitResult result;
  std::vector<std::unique_ptr<Model>> members;
  for (int i = 0; i < outputs; ++i) {
    const std::string name = estimation.front().outputs()[static_cast<std::size_t>(i)].name;
    Result<RecordSet> est = mimoMemberRecords(estimation, i);
    if (!est) return Error{"output " + name + ": " + est.message()};
    std::optional<RecordSet> held;
    if (validation) {
      Result<RecordSet> v = mimoMemberRecords(*validation, i);
      if (!v) return Error{"output " + name + ": " + v.message()};
      held = std::move(v).value();
    }
    Result<FitResult> fit = fitModel(*est, held ? &*held : nullptr, options,
                                     i == 0 ? progress : ProgressCallback{}, stop);
    if (!fit) return Error{"output " + name + ": " + fit.message()};
    members.push_back(std::move(fit->model));
    result.members.push_back(std::move(fit).value());
  }
  Result<MimoModel> model = MimoModel::create(std::move(members), inputs);
  if (!model) return model.error();
  result.model = std::make_unique<MimoModel>(std::move(model).value());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace airmotor
