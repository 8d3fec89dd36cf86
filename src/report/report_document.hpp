#pragma once
// A report as a list of blocks (headings, paragraphs, tables, figures, code), written as
// Markdown (figures linked) and as one self-contained HTML file (figures embedded as base64).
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
};

class ReportDocument {
 public:
  void heading(std::string text, int level = 2);
  void paragraph(std::string text);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void figure(std::string caption, std::string image);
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

}  // namespace ilosa::report
