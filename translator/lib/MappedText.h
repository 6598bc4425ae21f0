// Generated text made of pieces that come either from the annotated file (a line number there)
// or from msspc itself, rendered with `#line` directives wherever the compiler would otherwise
// number a line differently: errors and debuggers land in the user's file for the user's
// code, and in the generated file for msspc's.
#pragma once

#include <optional>
#include <string>

namespace msspc {

/// A piece of generated text: msspc's own (source_line 0) or the user's, from that line on.
struct TextPiece {
  std::string text;
  unsigned source_line = 0;
};

class MappedText {
 public:
  /// `output_name`: how directives name the generated file itself; `source_name`: the annotated
  /// file. Without `directives` the pieces are simply concatenated.
  MappedText(std::string output_name, std::string source_name, bool directives);

  /// Text whose first character is on line `piece.source_line` (from 1) of the annotated
  /// file, its later lines on the lines after it; or msspc's own text.
  void add(const TextPiece& piece) { add(piece.text, piece.source_line); }

  /// The text, with a last line that has no newline.
  std::string finish();

 private:
  void add(const std::string& text, unsigned source_line);
  void endLine();

  std::string output_name_, source_name_;
  bool directives_;
  std::string text_;
  std::string line_;                          // the line being built, not yet in text_
  std::optional<unsigned> line_from_source_;  // the first annotated line a piece of it comes from
  unsigned line_number_ = 1;                  // of line_ in the generated file
  bool presumed_source_ = false;              // where the compiler takes line_ from ...
  unsigned presumed_line_ = 1;                // ... and its number there
};

}  // namespace msspc
