#include "actuator_check_report.h"

#include <cstdio>
#include <sstream>

namespace hgv::can {
namespace {

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void PrintCheckTable(std::ostream& out, const std::vector<CheckResult>& results) {
  char line[64];
  out << "check              result   detail\n";
  for (const CheckResult& r : results) {
    std::snprintf(line, sizeof line, "%-18s %-8s ", r.name.c_str(), CheckOutcomeName(r.outcome));
    out << line << r.detail << "\n";
  }
  int pass = 0, fail = 0, skipped = 0;
  for (const CheckResult& r : results) {
    (r.outcome == CheckOutcome::kPass ? pass : r.outcome == CheckOutcome::kFail ? fail : skipped)++;
  }
  out << pass << " passed, " << fail << " failed, " << skipped << " skipped\n";
}

std::string JunitXml(const std::vector<CheckResult>& results, const std::string& target) {
  int failures = 0, skipped = 0;
  double total_s = 0.0;
  for (const CheckResult& r : results) {
    failures += r.outcome == CheckOutcome::kFail;
    skipped += r.outcome == CheckOutcome::kSkipped;
    total_s += r.duration_s;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"check-actuator\" tests=\""
    << results.size() << "\" failures=\"" << failures << "\" skipped=\"" << skipped << "\" time=\""
    << total_s << "\">\n";
  for (const CheckResult& r : results) {
    x << "  <testcase classname=\"" << XmlEscape(target) << "\" name=\"" << XmlEscape(r.name)
      << "\" time=\"" << r.duration_s << "\">";
    if (r.outcome == CheckOutcome::kFail) {
      x << "<failure message=\"" << XmlEscape(r.detail) << "\"/>";
    } else if (r.outcome == CheckOutcome::kSkipped) {
      x << "<skipped message=\"" << XmlEscape(r.detail) << "\"/>";
    } else {
      x << "<system-out>" << XmlEscape(r.detail) << "</system-out>";
    }
    x << "</testcase>\n";
  }
  x << "</testsuite>\n";
  return x.str();
}

bool AllPassed(const std::vector<CheckResult>& results) {
  for (const CheckResult& r : results) {
    if (r.outcome == CheckOutcome::kFail) return false;
  }
  return true;
}

}  // namespace hgv::can
