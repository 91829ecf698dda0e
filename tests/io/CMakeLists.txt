airmotor_add_test(test_csv SOURCES test_csv.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_csv_stream SOURCES test_csv_stream.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_sim_preset_json SOURCES test_sim_preset_json.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_model_json SOURCES test_model_json.cpp LIBS airmotor_io LABEL io)
