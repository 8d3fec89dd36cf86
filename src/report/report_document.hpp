#pragma once
// A report as a list of blocks (headings, paragraphs, tables, figures, code), written as
// Markdown (figures linked) and as one self-contained HTML file (figures embedded as base64).
// Headings and figures carry an anchor (anchor_of their text, or the figure's id) that both
// forms define, so a link "[Table II](#table-ii-…)" jumps there; the HTML renders the inline
// Markdown of paragraphs and cells (`code`, *emphasis*, **strong**, [text](target)).
#include <string>
#include <vector>

namespace ilosa::report {

struct Block {
  enum class Kind { kHeading, kParagraph, kTable, kFigure, kCode };
  Kind kind = Kind::kParagraph;
  int level = 2;                               ///< heading level
  std::string text;                            ///< heading/paragraph/code text; figure caption
  std::vector<std::string> header;             ///< table
  std::vector<std::vector<std::string>> rows;  ///< table
  std::string image;                           ///< figure: path relative to the report directory
  std::string anchor;                          ///< heading / figure: the id a link may jump to
};

class ReportDocument {
 public:
  void heading(std::string text, int level = 2);
  void paragraph(std::string text);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void figure(std::string caption, std::string image, std::string anchor = "");
  void code(std::string text);
  const std::vector<Block>& blocks() const { return blocks_; }

  std::string markdown() const;
  /// Images are read from `report_dir` and embedded; InvalidInput naming a missing one.
  std::string html(const std::string& report_dir, const std::string& title) const;

 private:
  std::vector<Block> blocks_;
};

/// RFC 4648 base64 of `bytes`.
std::string base64(const std::string& bytes);
/// &, <, >, " escaped for HTML text and attributes.
std::string html_escape(const std::string& text);
/// The id of a heading: ASCII letters and digits lower-cased, every other run of characters one
/// '-', none at either end ("Table II: unplugging, A′" → "table-ii-unplugging-a").
std::string anchor_of(const std::string& text);
/// Inline Markdown as HTML (escaped): `code`, **strong**, *emphasis*, [text](target); an
/// unmatched marker stays as it is.
std::string inline_html(const std::string& text);

}  // namespace ilosa::report
