// Issue 15 item 1: a model given in body axes (B negated) and in the pilot's
// sign is the same aircraft, so every criterion, the compensator design and
// the simulation read identical numbers; a sign that cannot be decided is
// refused naming the field unless the file states it.
#include "airframe/input_sign.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "airframe/aircraft_toml.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"
#include "lti/model_json.h"
#include "studies/hq_json.h"
#include "studies/hq_loop.h"
#include "studies/model_source.h"

namespace reckon::studies {
namespace {

using nlohmann::json;

// Every number in a and b equal to rtol (nulls, strings, bools exactly).
void expect_same(const json& a, const json& b, const std::string& where, double rtol = 1e-12) {
  ASSERT_EQ(a.type(), b.type()) << where;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = a.begin(); it != a.end(); ++it) {
      ASSERT_TRUE(b.contains(it.key())) << where << "." << it.key();
      expect_same(it.value(), b[it.key()], where + "." + it.key(), rtol);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t i = 0; i < a.size(); ++i) expect_same(a[i], b[i], where + "[" + std::to_string(i) + "]", rtol);
  } else if (a.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_NEAR(x, y, rtol * std::max(1.0, std::abs(x))) << where;
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// The catalogue aircraft's pilot model as a state-space JSON, optionally in
// body axes (first input negated) and with a stated "sign".
json model_doc(const std::string& aircraft, bool body, const std::string& sign = "") {
  lti::StateSpace sys = airframe::load_catalogue_aircraft(aircraft).pilot_model();
  json doc = lti::state_space_to_json(sys);
  doc["name"] = aircraft + "-json";
  if (body) {
    for (auto& row : doc["B"]) row[0] = -row[0].get<double>();
    for (auto& row : doc["D"]) row[0] = -row[0].get<double>();
  }
  if (!sign.empty()) doc["sign"] = sign;
  return doc;
}

// All three criteria and a compensated Bandwidth at several delays.
json criteria(const LoadedModel& m) {
  json out;
  const HqLoop plain = make_loop(m, "");
  const HqLoop pred = make_loop(m, "predictor:delay=0.2");
  const HqLoop lead = make_loop(m, "leadlag:method=crane,wc=3.5,delay=0.2");
  hq::BandwidthOptions bw;
  hq::NealSmithOptions ns;
  for (double d : {0.0, 0.1, 0.3}) {
    out["bandwidth"].push_back(bandwidth_json(hq::bandwidth(plain.at(d), bw)));
    out["neal_smith"].push_back(neal_smith_json(hq::neal_smith(plain.at(d), ns)));
    out["predictor_bandwidth"].push_back(bandwidth_json(hq::bandwidth(pred.at(d), bw)));
    out["leadlag_neal_smith"].push_back(neal_smith_json(hq::neal_smith(lead.at(d), ns)));
  }
  out["ocm"] = ocm_json(hq::ocm(plain.at(0.1), hq::OcmOptions{}));
  return out;
}

class BothConventions : public ::testing::TestWithParam<std::string> {};

TEST_P(BothConventions, BodyAxisJsonGivesThePilotSignResults) {
  const std::string ac = GetParam();
  const LoadedModel pilot = model_from_json(model_doc(ac, false), "pilot.json");
  const LoadedModel body = model_from_json(model_doc(ac, true), "body.json");
  const LoadedModel stated = model_from_json(model_doc(ac, true, "body"), "stated.json");
  EXPECT_EQ(pilot.input_sign.factor, 1);
  EXPECT_EQ(pilot.input_sign.convention, airframe::SignConvention::pilot);
  EXPECT_FALSE(pilot.input_sign.stated);
  EXPECT_EQ(body.input_sign.factor, -1);
  EXPECT_EQ(body.input_sign.convention, airframe::SignConvention::body);
  EXPECT_FALSE(body.input_sign.stated);
  EXPECT_EQ(stated.input_sign.factor, -1);
  EXPECT_TRUE(stated.input_sign.stated);
  // The flipped model is the pilot-sign one, entry for entry.
  EXPECT_EQ((body.sys.B() - pilot.sys.B()).norm(), 0.0);
  EXPECT_EQ((body.sys.D() - pilot.sys.D()).norm(), 0.0);
  const json reference = criteria(pilot);
  // And the catalogue aircraft itself (a TOML read through airframe).
  expect_same(criteria(load_model({ac, ""})), reference, ac + " catalogue");
  expect_same(criteria(body), reference, ac + " body");
  expect_same(criteria(stated), reference, ac + " stated body");
  // The Utility UAV's baseline Bandwidth in the pilot's sign (issue 15: 5.48
  // and 2.63 rad/s, not the 19.5 and 13.2 of the negative-gain response).
  if (ac == "utility-uav") {
    EXPECT_NEAR(reference["bandwidth"][0]["omega_180_rad_s"].get<double>(), 5.48, 0.01);
    EXPECT_NEAR(reference["bandwidth"][0]["omega_bw_rad_s"].get<double>(), 2.63, 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BothConventions, ::testing::Values("utility-uav", "f8-dfbw-landing", "vra-105"));

// A TOML whose elevator derivatives are in the pilot's sign (trailing edge
// up positive) reads as the same Aircraft, stated or detected.
TEST(AircraftTomlSign, PilotSignDerivativesReadAsTheBodyAxisAircraft) {
  const auto dir = airframe::catalogue_dir();
  std::ifstream in(dir / "utility-uav.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&text](const std::string& from, const std::string& to) {
    const auto i = text.find(from);
    ASSERT_NE(i, std::string::npos) << from;
    text.replace(i, from.size(), to);
  };
  replace("CL_delta_e_per_deg = 0.0031", "CL_delta_e_per_deg = -0.0031");
  replace("Cm_delta_e_per_deg = -0.018", "Cm_delta_e_per_deg = 0.018");
  const airframe::Aircraft ref = airframe::load_catalogue_aircraft("utility-uav");
  EXPECT_EQ(ref.input_sign.factor, 1);
  EXPECT_EQ(ref.input_sign.convention, airframe::SignConvention::body);
  for (const std::string& head : {std::string(""), std::string("sign = \"pilot\"\n")}) {
    const airframe::Aircraft a = airframe::parse_aircraft_toml(head + text, "pilot-sign.toml");
    EXPECT_EQ(a.input_sign.factor, -1);
    EXPECT_EQ(a.input_sign.convention, airframe::SignConvention::pilot);
    EXPECT_EQ(a.input_sign.stated, !head.empty());
    EXPECT_EQ(a.stability_derivatives->Cm_delta_e, ref.stability_derivatives->Cm_delta_e);
    EXPECT_EQ(a.derivatives.M_delta_e_per_s2, ref.derivatives.M_delta_e_per_s2);
    EXPECT_EQ(a.derivatives.Z_delta_e_m_s2, ref.derivatives.Z_delta_e_m_s2);
    const lti::StateSpace p = a.pilot_model(), q = ref.pilot_model();
    EXPECT_EQ((p.A() - q.A()).norm(), 0.0);
    EXPECT_EQ((p.B() - q.B()).norm(), 0.0);
  }
  // A stated sign is taken as stated: "body" on pilot-sign derivatives gives
  // the negative-gain aircraft, and an unknown word names the field.
  const airframe::Aircraft wrong = airframe::parse_aircraft_toml("sign = \"body\"\n" + text, "x.toml");
  EXPECT_EQ(wrong.input_sign.factor, 1);
  EXPECT_EQ(wrong.derivatives.M_delta_e_per_s2, -ref.derivatives.M_delta_e_per_s2);
  try {
    airframe::parse_aircraft_toml("sign = \"nose-up\"\n" + text, "x.toml");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sign");
    EXPECT_EQ(e.value(), "nose-up");
  }
}

// Every catalogue aircraft and mode is detected as body-axis derivatives,
// so its pilot model is unchanged (input_sign +1).
TEST(AircraftTomlSign, CatalogueIsDetectedInBodyAxes) {
  for (const std::string& name : airframe::catalogue_names()) {
    const airframe::Aircraft a = airframe::load_catalogue_aircraft(name);
    EXPECT_EQ(a.input_sign.factor, 1) << name;
    EXPECT_FALSE(a.input_sign.stated) << name;
    for (const std::string& mode : a.mode_names())
      EXPECT_EQ(airframe::low_frequency_sign(a.with_mode(mode).pilot_model()), 1) << name << ":" << mode;
  }
}

lti::StateSpace tf(std::vector<double> num, std::vector<double> den) {
  // Controllable canonical form of num/den (descending powers, den monic).
  const auto n = static_cast<Eigen::Index>(den.size()) - 1;
  lti::Matrix A = lti::Matrix::Zero(n, n), B = lti::Matrix::Zero(n, 1), C = lti::Matrix::Zero(1, n),
              D = lti::Matrix::Zero(1, 1);
  for (Eigen::Index i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (Eigen::Index j = 0; j < n; ++j) A(n - 1, j) = -den[static_cast<std::size_t>(n - j)];
  B(n - 1, 0) = 1.0;
  num.insert(num.begin(), den.size() - num.size(), 0.0);
  D(0, 0) = num[0];
  for (Eigen::Index j = 0; j < n; ++j)
    C(0, j) = num[static_cast<std::size_t>(n - j)] - num[0] * den[static_cast<std::size_t>(n - j)];
  return lti::StateSpace(A, B, C, D);
}

// Closed forms of the low-frequency asymptote's sign.
TEST(LowFrequencySign, ClosedForms) {
  EXPECT_EQ(airframe::low_frequency_sign(tf({-2}, {1, 0})), -1);             // -2/s
  EXPECT_EQ(airframe::low_frequency_sign(tf({3}, {1, 2, 5})), 1);            // 3/(s^2+2s+5)
  EXPECT_EQ(airframe::low_frequency_sign(tf({1, 0}, {1, 1})), 1);            // washout s/(s+1)
  EXPECT_EQ(airframe::low_frequency_sign(tf({-1, -1}, {1, 5, 6})), -1);      // -(s+1)/((s+2)(s+3))
  EXPECT_EQ(airframe::low_frequency_sign(tf({-1, 20}, {1, 5, 0})), 1);       // (20-s)/(s(s+5)): zero above the band
  EXPECT_EQ(airframe::low_frequency_sign(tf({2, 2}, {1, 3, 2, 0})), 1);      // 2(s+1)/(s(s+1)(s+2)): cancellation
  EXPECT_EQ(airframe::low_frequency_sign(tf({-4}, {1, 1, 0, 0})), -1);       // -4/(s^2(s+1))
}

// Undecidable: a non-minimum-phase zero or an unstable real pole below the
// pilot's band, or no response at all; refused naming "sign" unless stated.
TEST(LowFrequencySign, UndecidableIsRefusedNamingTheField) {
  const std::vector<lti::StateSpace> bad = {tf({-1, 0.5}, {1, 2, 0}),     // (0.5-s)/(s(s+2))
                                            tf({4}, {1, 2, -3}),          // 4/((s+3)(s-1))
                                            tf({0}, {1, 2})};             // 0
  for (const lti::StateSpace& sys : bad) {
    json doc = lti::state_space_to_json(sys);
    try {
      model_from_json(doc, "bad.json");
      ADD_FAILURE() << doc.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "sign") << e.what();
    }
    doc["sign"] = "pilot";
    const LoadedModel m = model_from_json(doc, "bad.json");
    EXPECT_EQ(m.input_sign.factor, 1);
    EXPECT_TRUE(m.input_sign.stated);
    doc["sign"] = "body";
    EXPECT_EQ(model_from_json(doc, "bad.json").input_sign.factor, -1);
  }
  json doc = lti::state_space_to_json(tf({1}, {1, 0}));
  doc["sign"] = 1;
  EXPECT_THROW(model_from_json(doc, "bad.json"), InputError);
}

TEST(LowFrequencySign, KeysInEveryOutput) {
  json doc;
  add_sign_keys(doc, {-1, airframe::SignConvention::body, false});
  EXPECT_EQ(doc["input_sign"], -1);
  EXPECT_EQ(doc["sign_convention"], "body");
  EXPECT_EQ(doc["sign_from"], "detected");
  EXPECT_NE(sign_note({-1, airframe::SignConvention::body, true}).find("input_sign -1"), std::string::npos);
  EXPECT_EQ(sign_note({1, airframe::SignConvention::pilot, true}), "");
}

}  // namespace
}  // namespace reckon::studies
