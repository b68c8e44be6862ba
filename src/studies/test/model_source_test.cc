// Model loading: a catalogue aircraft is its pilot model (theta per stick,
// baseline delay in), a state-space JSON is the system as written, and
// neither is an error naming the field.
#include "studies/model_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "airframe/catalogue.h"
#include "common/error.h"

namespace reckon::studies {
namespace {

TEST(LoadModel, CatalogueAircraftIsItsPilotModel) {
  const LoadedModel m = load_model({"utility-uav", ""});
  ASSERT_TRUE(m.aircraft);
  EXPECT_EQ(m.name, "utility-uav");
  const lti::StateSpace expected = airframe::load_catalogue_aircraft("utility-uav").pilot_model();
  EXPECT_EQ((m.sys.A() - expected.A()).norm(), 0.0);
  EXPECT_EQ((m.sys.B() - expected.B()).norm(), 0.0);
  EXPECT_DOUBLE_EQ(m.sys.delay_s(), 0.183);  // the thesis's baseline system delay
}

TEST(LoadModel, StateSpaceJsonAsWritten) {
  const auto path = std::filesystem::temp_directory_path() / "reckon_studies_lag.json";
  std::ofstream(path) << R"({"name": "lag", "A": [[-2]], "B": [[2]], "C": [[1]], "D": [[0]], "delay_s": 0.05})";
  const LoadedModel m = load_model({"", path.string()});
  EXPECT_FALSE(m.aircraft);
  EXPECT_EQ(m.name, "lag");
  EXPECT_DOUBLE_EQ(m.sys.A()(0, 0), -2.0);
  EXPECT_DOUBLE_EQ(m.sys.delay_s(), 0.05);
  std::filesystem::remove(path);
}

TEST(LoadModel, NeitherOrBothNamesTheField) {
  for (const ModelSource& s : {ModelSource{"", ""}, ModelSource{"utility-uav", "x.toml"}}) {
    try {
      load_model(s);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "model_source");
    }
  }
}

}  // namespace
}  // namespace reckon::studies
