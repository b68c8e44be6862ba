#include "identify/flight_data_source.h"

#include <cmath>

#include "common/error.h"
#include "common/number.h"
#include "identify/session_flight_data.h"

namespace reckon::identify {

FlightDataSource flight_data_source(const std::string& csv, const std::string& db, const std::string& pass_text) {
  if (csv.empty() == db.empty())
    throw InputError(csv.empty() ? "data" : "db", csv.empty() ? "''" : "'" + db + "'",
                     csv.empty() ? "give --data FILE.csv, or --db SESSION --pass N" : "give --data or --db, not both");
  if (db.empty() != pass_text.empty())
    throw InputError(db.empty() ? "pass" : "db", db.empty() ? "'" + pass_text + "'" : "'" + db + "'",
                     db.empty() ? "--pass belongs with --db" : "--db needs --pass N (record list shows the ids)");
  FlightDataSource s{csv, db, 0};
  if (!pass_text.empty()) {
    const double id = parse_number("pass", pass_text);
    if (id < 1 || id != std::floor(id) || id > 9e15)
      throw InputError("pass", "'" + pass_text + "'", "a pass id is a whole number >= 1 (record list shows them)");
    s.pass = static_cast<record::PassId>(id);
  }
  return s;
}

FlightData load_flight_data(const FlightDataSource& source) {
  return source.db_path.empty() ? load_flight_data_csv(source.csv_path)
                                : load_flight_data_from_session(source.db_path, source.pass);
}

std::string source_name(const FlightDataSource& source) {
  return source.db_path.empty() ? source.csv_path : source.db_path + " pass " + std::to_string(source.pass);
}

std::string default_estimate_text(const FlightDataSource& source) {
  return source.db_path.empty() ? "" : "default,input_delay";
}

}  // namespace reckon::identify
