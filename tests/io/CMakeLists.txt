airmotor_add_test(test_csv SOURCES test_csv.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_csv_stream SOURCES test_csv_stream.cpp LIBS airmotor_io LABEL io)
