// The verdict rule every notebook's claims use (notebooks_cpp/claim.h), on hand-computed cases:
// two standard errors of (std 2, n 4) are exactly 2.
#include <cmath>

#include <gtest/gtest.h>

#include "claim.h"

using scx::experiments::MeanStd;
using namespace scx::notebook;

TEST(Claim, ADifferenceHoldsBeyondTwoStandardErrorsInThePapersDirection) {
  EXPECT_EQ(directionVerdict(MeanStd{2.5, 2.0, 4}, +1), Verdict::Holds);
  EXPECT_EQ(directionVerdict(MeanStd{-2.5, 2.0, 4}, -1), Verdict::Holds);
  EXPECT_EQ(directionVerdict(MeanStd{2.0, 2.0, 4}, +1), Verdict::Partly);  // at the margin: not beyond it
  EXPECT_EQ(directionVerdict(MeanStd{0.1, 2.0, 4}, +1), Verdict::Partly);
  EXPECT_EQ(directionVerdict(MeanStd{0.0, 2.0, 4}, +1), Verdict::DoesNotHold);
  EXPECT_EQ(directionVerdict(MeanStd{-0.1, 2.0, 4}, +1), Verdict::DoesNotHold);
  EXPECT_EQ(directionVerdict(MeanStd{2.5, 2.0, 4}, -1), Verdict::DoesNotHold);
}

TEST(Claim, OnePairResolvesNothing) {
  EXPECT_EQ(directionVerdict(MeanStd{5.0, NAN, 1}, +1), Verdict::Partly);
  EXPECT_EQ(directionVerdict(MeanStd{-5.0, NAN, 1}, +1), Verdict::DoesNotHold);
  EXPECT_EQ(parityVerdict(MeanStd{0.0, NAN, 1}), Verdict::Partly);
  EXPECT_EQ(directionVerdict(MeanStd{NAN, NAN, 0}, +1), Verdict::DoesNotHold);
}

TEST(Claim, OnParHoldsWithinTwoStandardErrors) {
  EXPECT_EQ(parityVerdict(MeanStd{2.0, 2.0, 4}), Verdict::Holds);
  EXPECT_EQ(parityVerdict(MeanStd{-2.0, 2.0, 4}), Verdict::Holds);
  EXPECT_EQ(parityVerdict(MeanStd{2.1, 2.0, 4}), Verdict::DoesNotHold);
}

TEST(Claim, AtLeastAsFailsOnlyBeyondTwoStandardErrorsTheOtherWay) {
  EXPECT_EQ(notWorseVerdict(MeanStd{-2.0, 2.0, 4}, +1), Verdict::Holds);
  EXPECT_EQ(notWorseVerdict(MeanStd{5.0, 2.0, 4}, +1), Verdict::Holds);
  EXPECT_EQ(notWorseVerdict(MeanStd{-2.1, 2.0, 4}, +1), Verdict::DoesNotHold);
  EXPECT_EQ(notWorseVerdict(MeanStd{2.1, 2.0, 4}, -1), Verdict::DoesNotHold);
}

TEST(Claim, APartsVerdictsCombine) {
  EXPECT_EQ(allOf({Verdict::Holds, Verdict::Holds}), Verdict::Holds);
  EXPECT_EQ(allOf({Verdict::Holds, Verdict::Partly}), Verdict::Partly);
  EXPECT_EQ(allOf({Verdict::Holds, Verdict::DoesNotHold}), Verdict::Partly);
  EXPECT_EQ(allOf({Verdict::Partly, Verdict::DoesNotHold}), Verdict::Partly);
  EXPECT_EQ(allOf({Verdict::DoesNotHold, Verdict::DoesNotHold}), Verdict::DoesNotHold);
  EXPECT_EQ(allOf({}), Verdict::DoesNotHold);
  EXPECT_STREQ(verdictName(Verdict::DoesNotHold), "does not hold");
}

TEST(Claim, PartsJoinTheirWordsAndCombineTheirVerdicts) {
  Parts parts(", ");
  EXPECT_EQ(parts.text(), "");
  EXPECT_EQ(parts.verdict(), Verdict::DoesNotHold);
  parts.add("a +3 %", {Verdict::Holds});
  parts.add("", {Verdict::Holds});  // a verdict whose numbers are written elsewhere
  parts.add("b +1 %", {Verdict::Holds, Verdict::Holds});
  EXPECT_EQ(parts.text(), "a +3 %, b +1 %");
  EXPECT_EQ(parts.verdict(), Verdict::Holds);
  parts.add("c -2 %", {Verdict::DoesNotHold});
  EXPECT_EQ(parts.text(), "a +3 %, b +1 %, c -2 %");
  EXPECT_EQ(parts.verdict(), Verdict::Partly);
  EXPECT_EQ(Parts().verdict(), allOf({}));
}
