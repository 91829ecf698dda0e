#include "cli/model_plant_file.h"

#include <QString>

#include "io/model_json.h"
#include "plant/model_plant.h"

namespace airmotor::cli {

Result<std::unique_ptr<Plant>> openModelPlant(const std::string& path, double tsOption) {
  const QString file = QString::fromStdString(path);
  Result<std::unique_ptr<Model>> model = readModelFile(file);
  if (!model) return model.error();
  Result<ModelData> data = readModelData(file);
  if (!data) return data.error();
  ModelPlantOptions o = modelPlantOptionsOf(*data);
  if (tsOption > 0.0) o.ts = tsOption;
  // std::string::append, not operator+: GCC 12 warns falsely (-Wrestrict) on the chains here.
  if (!(o.ts > 0.0))
    return Error{
        std::string(path).append(": the model does not record its sample time; give --ts")};
  o.name = std::string("model ").append(path);
  Result<ModelPlant> plant = ModelPlant::create(std::move(model).value(), o);
  if (!plant) return Error{std::string(path).append(": ").append(plant.message())};
  return std::unique_ptr<Plant>(std::make_unique<ModelPlant>(std::move(plant).value()));
}

}  // namespace airmotor::cli
