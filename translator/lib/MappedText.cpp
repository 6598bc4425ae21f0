#include "MappedText.h"

namespace msspc {
namespace {

std::string quotedName(const std::string& name) {
  std::string out = "\"";
  for (char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

MappedText::MappedText(std::string output_name, std::string source_name, bool directives)
    : output_name_(std::move(output_name)), source_name_(std::move(source_name)), directives_(directives) {}

void MappedText::add(const std::string& text, unsigned source_line) {
  size_t start = 0;
  while (start < text.size()) {
    size_t newline = text.find('\n', start);
    size_t end = newline == std::string::npos ? text.size() : newline + 1;
    // A line that holds any of the user's text is theirs: `int mssp_user_main(...)`, or the
    // `{ ... }` generated in place of a function body, keeps the number of the line it replaced.
    if (source_line && !line_from_source_) line_from_source_ = source_line;
    line_.append(text, start, end - start);
    if (newline == std::string::npos) return;
    endLine();
    if (source_line) ++source_line;
    start = end;
  }
}

void MappedText::endLine() {
  bool from_source = line_from_source_.has_value();
  unsigned wanted = from_source ? *line_from_source_ : line_number_;
  if (directives_ && (from_source != presumed_source_ || wanted != presumed_line_)) {
    if (!from_source) ++wanted;  // the directive takes this line's place
    text_ += "#line " + std::to_string(wanted) + " " + quotedName(from_source ? source_name_ : output_name_) + "\n";
    ++line_number_;
    presumed_source_ = from_source;
    presumed_line_ = wanted;
  }
  text_ += line_;
  line_.clear();
  line_from_source_.reset();
  ++line_number_;
  ++presumed_line_;
}

std::string MappedText::finish() {
  if (!line_.empty()) endLine();
  return std::move(text_);
}

}  // namespace msspc
