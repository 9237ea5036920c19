# test_csv_out compares cli/csv_out with cli/table_io: it links bn_host.
target_link_libraries(test_csv_out PRIVATE bn_host)
