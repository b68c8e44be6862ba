// The loop a criterion analyses: the plant with the additional delay, a
// tf: block in series in front of it, or a compensator's pilot view.
#include "studies/hq_loop.h"

#include <gtest/gtest.h>

#include <complex>

#include "common/error.h"
#include "lti/frequency_response.h"

namespace reckon::studies {
namespace {

using cd = std::complex<double>;

TEST(MakeLoop, BarePlantCarriesTheAdditionalDelay) {
  const LoadedModel m = load_model({"utility-uav", ""});
  const HqLoop loop = make_loop(m, "");
  EXPECT_TRUE(loop.compensator.empty());
  EXPECT_DOUBLE_EQ(loop.model_delay_s, 0.183);
  for (double w : {0.5, 2.0, 8.0}) {
    const cd want = lti::freq_response(m.sys, w) * std::exp(cd(0, -w * 0.1));
    EXPECT_LT(std::abs(loop.at(0.1).response(w) - want), 1e-12 * std::abs(want)) << w;
  }
}

TEST(MakeLoop, TfBlockInSeriesIsItsTransferFunction) {
  // (s + 1)/(0.1 s + 1) in front of the plant: the loop's response is the
  // plant's times (jw + 1)/(0.1 jw + 1).
  const LoadedModel m = load_model({"utility-uav", ""});
  const HqLoop loop = make_loop(m, "tf:num=1,1;den=0.1,1");
  EXPECT_EQ(loop.compensator, "tf:num=1,1;den=0.1,1");
  for (double w : {0.5, 2.0, 8.0}) {
    const cd s(0, w);
    const cd want = lti::freq_response(m.sys, w, 0.05) * (s + 1.0) / (0.1 * s + 1.0);
    EXPECT_LT(std::abs(loop.at(0.05).response(w) - want), 1e-10 * std::abs(want)) << w;
  }
}

TEST(MakeLoop, MalformedBlockNamesTheField) {
  const LoadedModel m = load_model({"utility-uav", ""});
  try {
    make_loop(m, "tf:num=1,1");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "compensator");
  }
  try {
    make_loop(m, "tf:num=1,x;den=1,1");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "compensator.num");
  }
}

}  // namespace
}  // namespace reckon::studies
