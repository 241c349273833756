// SourceFile: deck text -> card images.
#include "base/source.hpp"

namespace csmp {

namespace {
void AppendExpandingTabs(std::string_view line, std::string& out) {
  if (line.find('\t') == std::string_view::npos) {  // most cards: copied whole
    out.append(line);
    return;
  }
  const size_t begin = out.size();
  for (char c : line) {
    if (c == '\t') {
      do out.push_back(' ');
      while ((out.size() - begin) % 8 != 0);
    } else {
      out.push_back(c);
    }
  }
}
}  // namespace

SourceFile::SourceFile(std::string path, std::string_view text) : path_(std::move(path)) {
  // A UTF-8 byte-order mark (editors on Windows write one) is no part of the first card.
  size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  text_.reserve(text.size() - start);
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    AppendExpandingTabs(line, text_);
    starts_.push_back(text_.size());
    start = end + 1;
  }
}

std::string_view SourceFile::Line(uint32_t line) const {
  if (line == 0 || line > line_count()) return {};
  return std::string_view(text_).substr(starts_[line - 1], starts_[line] - starts_[line - 1]);
}

uint32_t SourceSet::Add(SourceFile file) {
  files_.push_back(std::move(file));
  return static_cast<uint32_t>(files_.size() - 1);
}

}  // namespace csmp
