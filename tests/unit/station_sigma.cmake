# test_station_sigma calls cli/stations (the survey listing's sigmas): it links bn_host.
target_link_libraries(test_station_sigma PRIVATE bn_host)
