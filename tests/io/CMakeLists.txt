airmotor_add_test(test_csv SOURCES test_csv.cpp LIBS airmotor_io LABEL io)
