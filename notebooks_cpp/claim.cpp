#include "claim.h"

#include <algorithm>
#include <cmath>

namespace scx::notebook {

const char* const kVerdictRule =
    "A difference the paper reports is compared over runs paired by world and seed: it **holds** where its "
    "mean lies in the paper's direction by more than two standard errors (std / sqrt(pairs)), **partly** where "
    "it lies in the paper's direction within two, and **does not hold** at zero or in the other direction; "
    "\"on par\" holds within two standard errors, \"at least as\" unless the other direction is beyond two. A claim of "
    "several parts holds where every part holds, does "
    "not hold where none holds even partly, and partly otherwise.";

const char* verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Holds:
      return "holds";
    case Verdict::Partly:
      return "partly";
    case Verdict::DoesNotHold:
      return "does not hold";
  }
  return "";
}

namespace {

double twoStandardErrors(const experiments::MeanStd& m) { return 2.0 * m.standardError(); }

}  // namespace

Verdict directionVerdict(const experiments::MeanStd& difference, int sign) {
  const double along = sign * difference.mean, margin = twoStandardErrors(difference);
  if (!std::isfinite(along) || along <= 0.0) return Verdict::DoesNotHold;
  return std::isfinite(margin) && along > margin ? Verdict::Holds : Verdict::Partly;
}

Verdict parityVerdict(const experiments::MeanStd& difference) {
  const double margin = twoStandardErrors(difference);
  if (!std::isfinite(difference.mean)) return Verdict::DoesNotHold;
  if (!std::isfinite(margin)) return Verdict::Partly;
  return std::abs(difference.mean) <= margin ? Verdict::Holds : Verdict::DoesNotHold;
}

Verdict notWorseVerdict(const experiments::MeanStd& difference, int sign) {
  return directionVerdict(difference, -sign) == Verdict::Holds ? Verdict::DoesNotHold : Verdict::Holds;
}

Verdict allOf(const std::vector<Verdict>& parts) {
  auto count = [&](Verdict v) { return std::count(parts.begin(), parts.end(), v); };
  if (!parts.empty() && count(Verdict::Holds) == static_cast<long>(parts.size())) return Verdict::Holds;
  if (count(Verdict::DoesNotHold) == static_cast<long>(parts.size())) return Verdict::DoesNotHold;
  return Verdict::Partly;
}

void Parts::add(const std::string& words, std::initializer_list<Verdict> verdicts) {
  if (!words.empty()) text_ += (text_.empty() ? "" : separator_) + words;
  verdicts_.insert(verdicts_.end(), verdicts);
}

}  // namespace scx::notebook
