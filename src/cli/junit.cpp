#include "cli/junit.hpp"

#include <cstdio>

namespace csmp::cli {

namespace {

std::string Time(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

// JUnit has three ways for a test not to pass: failure (the check failed),
// error (it could not be checked) and skipped; a timeout is a failure.
std::string Body(const CaseResult& r) {
  const char* tag = nullptr;
  switch (r.verdict) {
    case Verdict::kOk:
      return "";
    case Verdict::kNoExpected:
      if (r.details.empty()) return "      <skipped message=\"no expected output\"/>\n";
      tag = "failure";
      break;
    case Verdict::kError:
      tag = "error";
      break;
    default:
      tag = "failure";
  }
  std::string first = r.details.substr(0, r.details.find('\n'));
  return std::string("      <") + tag + " message=\"" + XmlEscape(first) + "\" type=\"" +
         VerdictName(r.verdict) + "\">" + XmlEscape(r.details) + "</" + tag + ">\n";
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') continue;  // not allowed in XML 1.0
    switch (ch) {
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
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string JunitReport(const std::vector<JunitCase>& cases, double seconds) {
  int failures = 0, errors = 0, skipped = 0;
  std::string body;
  for (const JunitCase& c : cases) {
    const CaseResult& r = *c.result;
    std::string inner = Body(r);
    if (r.verdict == Verdict::kError)
      ++errors;
    else if (inner.find("<failure") != std::string::npos)
      ++failures;
    else if (!inner.empty())
      ++skipped;
    body += "    <testcase name=\"" + XmlEscape(c.name) + "\" classname=\"" +
            XmlEscape(c.classname) + "\" time=\"" + Time(r.seconds) + "\"";
    body += inner.empty() ? "/>\n" : ">\n" + inner + "    </testcase>\n";
  }
  std::string counts = " tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
                       std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\"";
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"csmp test\"" + counts +
         " time=\"" + Time(seconds) + "\">\n  <testsuite name=\"csmp test\"" + counts +
         " skipped=\"" + std::to_string(skipped) + "\" time=\"" + Time(seconds) + "\">\n" + body +
         "  </testsuite>\n</testsuites>\n";
}

}  // namespace csmp::cli
