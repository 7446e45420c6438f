#pragma once
// A finding of the paper checked on scx's runs: the paper's sentence, scx's answer with its
// numbers, and a verdict that the notebook computes from the runs by the one rule below, the same
// in every notebook. runNotebook puts a notebook's claims first in its report and into
// REPORT_DIR/claims.json, which experiments/results/catalogue.py gathers into the results' table.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "scx/experiments/group_stats.h"

namespace scx::notebook {

enum class Verdict { Holds, Partly, DoesNotHold };
const char* verdictName(Verdict verdict);  // "holds", "partly", "does not hold"

struct Claim {
  std::string id;     // unique within its notebook: claims.json's key
  std::string paper;  // the paper's claim in one sentence, naming the quantity, section and label
  std::string scx;    // scx's answer in one sentence, with its numbers
  Verdict verdict = Verdict::DoesNotHold;
  std::string evidence;  // the runs behind the answer; where it does not hold, the cause as far as they show it
};

// The rule, for a difference the paper reports (`sign` +1: the paper finds it positive, -1:
// negative), given the difference's mean and sample std over n paired runs: it holds in the paper's
// direction by more than two standard errors, partly in the paper's direction within two, and does
// not hold at zero or in the other direction. Under two pairs nothing is resolved: partly at most.
Verdict directionVerdict(const experiments::MeanStd& difference, int sign);
// For "on par": holds within two standard errors of zero, does not hold beyond (partly under two pairs).
Verdict parityVerdict(const experiments::MeanStd& difference);
// For "at least as": holds unless the difference lies against the paper's direction by more than
// two standard errors.
Verdict notWorseVerdict(const experiments::MeanStd& difference, int sign);
// A claim of several parts: holds where every part holds, does not hold where no part holds or
// partly holds, partly otherwise.
Verdict allOf(const std::vector<Verdict>& parts);

// A claim of several parts as a notebook assembles it: each part's words, joined by `separator`,
// and its verdicts, combined by allOf.
class Parts {
 public:
  explicit Parts(std::string separator = "; ") : separator_(std::move(separator)) {}
  // One part: its words (empty: a verdict whose numbers are written elsewhere) and its verdicts.
  void add(const std::string& words, std::initializer_list<Verdict> verdicts);
  const std::string& text() const { return text_; }
  Verdict verdict() const { return allOf(verdicts_); }

 private:
  std::string separator_, text_;
  std::vector<Verdict> verdicts_;
};
// The rule in words, printed above every notebook's claims.
extern const char* const kVerdictRule;

}  // namespace scx::notebook
