#include "cli/test_cases.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "cli/read_file.hpp"
#include "cli/text.hpp"

namespace csmp::cli {

namespace fs = std::filesystem;

namespace {

// "csmp-test:" after the comment mark, in any case; npos if the line is not one.
size_t OptionStart(const std::string& line, char mark) {
  std::string t = Trim(line);
  if (t.empty() || t[0] != mark) return std::string::npos;
  std::string rest = Trim(t.substr(1));
  if (Upper(rest.substr(0, 10)) != "CSMP-TEST:") return std::string::npos;
  return line.find(':', line.find(mark)) + 1;
}

void AddWords(const std::string& s, std::vector<std::string>& words) {
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
}

bool ReadNumber(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// A .dat file is a deck when it has a TIMER card and an END card (the two every
// runnable deck has); data files for FORTRAN READs and PREPARE output have neither.
bool DatIsDeck(const std::string& path) {
  std::string why;
  std::optional<std::string> text = ReadWholeFile(path, why);
  if (!text) return false;
  bool timer = false, end = false;
  std::istringstream in(*text);
  for (std::string line; std::getline(in, line);) {
    std::string card = Upper(Trim(line.substr(0, 72)));
    if (card.rfind("TIMER", 0) == 0 && (card.size() == 5 || card[5] == ' ')) timer = true;
    if (card == "END") end = true;
  }
  return timer && end;
}

bool IsDeck(const fs::path& p) {
  std::string ext = p.extension().string();
  if (ext == ".csmp" || ext == ".csm") return true;
  return ext == ".dat" && DatIsDeck(p.string());
}

// NAME.expected.EXT beside DECK = NAME.csmp (only the last extension goes).
std::vector<std::pair<std::string, ExpectedKind>> ExpectedFiles(const fs::path& deck) {
  std::vector<std::pair<std::string, ExpectedKind>> out;
  fs::path stem = deck;
  stem.replace_extension();
  for (auto [ext, kind] : {std::pair{".expected.txt", ExpectedKind::kTable},
                           std::pair{".expected.csv", ExpectedKind::kCsv},
                           std::pair{".expected.json", ExpectedKind::kJson}}) {
    std::error_code ec;
    fs::path p = stem.string() + ext;
    if (fs::exists(p, ec)) out.push_back({p.string(), kind});
  }
  return out;
}

void CollectDecks(const std::string& path, std::vector<std::string>& decks,
                  std::vector<std::string>& errors) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    errors.push_back("cannot read '" + path + "': No such file or directory");
  } else if (fs::is_directory(st)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file() && IsDeck(it->path()))
        decks.push_back(it->path().lexically_normal().string());
    if (ec) errors.push_back("cannot read '" + path + "': " + ec.message());
  } else {
    decks.push_back(path);  // named on the command line: a deck whatever its name
  }
}

// Options of the deck's cards, then of the expected file's header.
void ReadOptions(TestCase& c) {
  std::string why;
  std::vector<std::string> words;
  if (std::optional<std::string> deck = ReadWholeFile(c.deck, why)) {
    words = OptionWords(*deck, true, false);
  } else {
    c.problem = "cannot read deck '" + c.deck + "': " + why;
    return;
  }
  if (!c.expected.empty()) {
    std::optional<std::string> text = ReadWholeFile(c.expected, why);
    if (!text) {
      c.problem = "cannot read '" + c.expected + "': " + why;
      return;
    }
    std::vector<std::string> header = OptionWords(*text, false, false);
    words.insert(words.end(), header.begin(), header.end());
  }
  std::string bad = ApplyOptions(words, c.options);
  if (!bad.empty()) c.problem = "csmp-test options: " + bad;
}

// An expected file claimed by more than one deck (NAME.csmp and NAME.csm) is an
// error for each of them: which deck it belongs to cannot be told.
void MarkSharedExpected(std::vector<TestCase>& cases) {
  std::map<std::string, std::vector<size_t>> claims;
  for (size_t i = 0; i < cases.size(); ++i)
    if (!cases[i].expected.empty()) claims[cases[i].expected].push_back(i);
  for (const auto& [file, who] : claims) {
    if (who.size() < 2) continue;
    std::string names;
    for (size_t i : who) names += (names.empty() ? "" : ", ") + cases[i].deck;
    for (size_t i : who)
      cases[i].problem = "expected file '" + file + "' is claimed by several decks: " + names;
  }
}

}  // namespace

namespace {

// A line of an expected file's header: `#` first (old listings never start so).
bool IsHeaderLine(const std::string& line) {
  std::string t = Trim(line);
  return !t.empty() && t[0] == '#';
}

}  // namespace

std::vector<std::string> OptionWords(std::string& text, bool deck, bool blank) {
  std::vector<std::string> words;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    size_t len = (nl == std::string::npos ? text.size() : nl) - pos;
    std::string line = text.substr(pos, len);
    size_t at = OptionStart(line, deck ? '*' : '#');
    if (at != std::string::npos) AddWords(line.substr(at), words);
    if (!deck && IsHeaderLine(line)) {
      if (blank) text.replace(pos, len, std::string(len, ' '));
    } else if (!deck) {
      break;  // the header ends at the first other line, a blank one too
    }
    pos += len + 1;
  }
  return words;
}

std::string HeaderLines(const std::string& text) {
  std::istringstream in(text);
  std::string head;
  for (std::string line; std::getline(in, line) && IsHeaderLine(line);) head += line + "\n";
  return head;
}

std::string ApplyOptions(const std::vector<std::string>& words, CaseOptions& o) {
  for (size_t i = 0; i < words.size(); ++i) {
    std::string name = words[i], value;
    bool has_value = false;
    if (size_t eq = name.find('=');
        eq != std::string::npos && name.rfind("--", 0) == 0 && name.substr(0, eq) != "--set") {
      value = name.substr(eq + 1), name = name.substr(0, eq), has_value = true;
    }
    if (name == "--allow-unset" || name == "--free-form") {
      o.run_args.push_back(name);
      continue;
    }
    if (!has_value) {
      if (i + 1 == words.size()) return "'" + name + "' needs a value";
      value = words[++i];
    }
    double x = 0;
    bool number = ReadNumber(value, x);
    if (name == "--set" || name == "--method") {
      o.run_args.insert(o.run_args.end(), {name, value});
    } else if ((name == "--relerr" || name == "--abserr") && number && x > 0) {
      o.run_args.insert(o.run_args.end(), {name, value});
    } else if (name == "--digits" && number && x >= 1 && x <= 17 && x == static_cast<int>(x)) {
      o.compare.digits = static_cast<int>(x), o.compare.rtol = 0;
    } else if (name == "--rtol" && number && x > 0) {
      o.compare.rtol = x, o.compare.digits = 0;
    } else if (name == "--atol" && number && x > 0) {
      o.compare.atol = x;
    } else if (name == "--timeout" && number && x > 0) {
      o.timeout = x;
    } else {
      return "'" + name + " " + value + "' is not an option of csmp test decks";
    }
  }
  return "";
}

std::vector<TestCase> FindCases(const std::vector<std::string>& paths,
                                std::vector<std::string>& errors) {
  std::vector<std::string> decks;
  for (const std::string& p : paths) CollectDecks(p, decks, errors);
  std::sort(decks.begin(), decks.end());
  std::vector<TestCase> cases;
  std::vector<std::string> seen;  // the same deck reached twice runs once
  for (const std::string& d : decks) {
    std::error_code ec;
    std::string canon = fs::weakly_canonical(d, ec).string();
    if (std::find(seen.begin(), seen.end(), canon) != seen.end()) continue;
    seen.push_back(canon);
    std::vector<std::pair<std::string, ExpectedKind>> expected = ExpectedFiles(d);
    if (expected.empty()) expected.push_back({"", ExpectedKind::kNone});
    for (const auto& [file, kind] : expected) {
      TestCase c{d, file, kind, {}, ""};
      ReadOptions(c);
      cases.push_back(std::move(c));
    }
  }
  MarkSharedExpected(cases);
  return cases;
}

}  // namespace csmp::cli
