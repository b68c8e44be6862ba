#pragma once
// Where `identify derivatives` reads its flight data: a CSV file, or one pass
// of the station's session database (session_flight_data.h). The checks of
// the pair, the loading, the name a report gives the data, and the estimate
// list used when none is given live here, once, for every front end.
#include <string>

#include "identify/flight_data.h"
#include "record/session_reader.h"

namespace reckon::identify {

struct FlightDataSource {
  std::string csv_path;  // or
  std::string db_path;
  record::PassId pass = 0;  // with db_path
};

// Exactly one of csv / db; a db needs a pass (a whole number >= 1 given as
// text) and a csv takes none. InputError naming data, db or pass.
FlightDataSource flight_data_source(const std::string& csv, const std::string& db, const std::string& pass_text);
FlightData load_flight_data(const FlightDataSource& source);
// "FILE.csv" or "SESSION.db pass N".
std::string source_name(const FlightDataSource& source);
// The --estimate text when none is given: a session pass also estimates
// input_delay, since its responses are the downlink delay older than its
// elevator (session_flight_data.h); a CSV the default set.
std::string default_estimate_text(const FlightDataSource& source);

}  // namespace reckon::identify
