# airmotor_core: the engine. C++20, Eigen and the standard library only -- no Qt on its
# include path, so a Qt include here is a build error; and its include root is core/engine, not
# core/, so an io include ("io/csv.h") is one too (CTest layering_core_cannot_include_io).
add_library(airmotor_core STATIC
  common/result.h
  common/random.h
  common/numbers.h
  common/overloaded.h
  signal/coverage.h signal/coverage.cpp
  signal/time_series.h signal/time_series.cpp
  signal/excitation.h signal/excitation.cpp
  signal/excitation_spec.h signal/excitation_spec.cpp
  signal/normalisation.h signal/normalisation.cpp
  signal/filters.h signal/filters.cpp
  signal/resample.h signal/resample.cpp
  signal/records.h signal/records.cpp
  signal/split.h signal/split.cpp
  plant/pneumatics.h plant/pneumatics.cpp
  plant/friction.h plant/friction.cpp
  plant/air_motor.h plant/air_motor.cpp
  plant/air_motor_fields.h plant/air_motor_fields.cpp
  plant/plant.h
  plant/sample_loop.h plant/sample_loop.cpp
  plant/static_map.h plant/static_map.cpp
  plant/actuator.h plant/actuator.cpp
  plant/model_plant.h plant/model_plant.cpp
  plant/linear_plant.h plant/linear_plant.cpp
  model/elman.h model/elman.cpp
  model/narx.h model/narx.cpp
  model/mlp.h model/mlp.cpp
  model/tansig.h model/tansig.cpp
  model/narx_mlp.h model/narx_mlp.cpp
  model/arx.h model/arx.cpp
  model/membership.h model/membership.cpp
  model/anfis.h model/anfis.cpp model/anfis_init.cpp
  model/narx_anfis.h model/narx_anfis.cpp
  model/mimo.h model/mimo.cpp
  train/training.h train/training_support.h train/training.cpp
  train/levenberg_marquardt.h train/levenberg_marquardt.cpp
  train/trust_region.h train/trust_region.cpp
  train/anfis_training.h train/anfis_training.cpp
  train/gradient_descent.h train/gradient_descent.cpp
  train/least_squares.h
  train/stacked_problem.h train/stacked_problem.cpp
  train/fit.h train/fit.cpp
  train/mimo_fit.h train/mimo_fit.cpp
  train/structure_search.h train/structure_search.cpp
  validate/metrics.h validate/metrics.cpp
  validate/correlation.h validate/correlation.cpp
  validate/validation.h validate/validation.cpp
  validate/prediction.h validate/prediction.cpp
  control/pi_controller.h control/pi_controller.cpp
  control/step_metrics.h control/step_metrics.cpp
  control/closed_loop.h control/closed_loop.cpp
  control/tuning.h control/tuning.cpp
  control/relay.h control/relay.cpp
  control/gain_schedule.h control/gain_schedule.cpp
  control/setpoint_profile.h control/setpoint_profile.cpp
  control/reversal.h control/reversal.cpp
  model/model.h model/model.cpp
)
target_include_directories(airmotor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor_core PUBLIC Eigen3::Eigen airmotor_warnings)
target_compile_features(airmotor_core PUBLIC cxx_std_20)
set_target_properties(airmotor_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
airmotor_unity(airmotor_core)
airmotor_pch(airmotor_core ${airmotor_pch_eigen} ${airmotor_pch_std})
