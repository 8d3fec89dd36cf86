#include "report/report_document.hpp"

#include <filesystem>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"

namespace ilosa::report {
namespace {

// A table cell in Markdown: pipes would end the cell, newlines the row.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

void ReportDocument::heading(std::string text, int level) {
  require(level >= 1 && level <= 6, "heading level must be 1 … 6, got ", level);
  Block b;
  b.kind = Block::Kind::kHeading;
  b.level = level;
  b.anchor = anchor_of(text);
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void ReportDocument::paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::kParagraph;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void ReportDocument::table(std::vector<std::string> header,
                           std::vector<std::vector<std::string>> rows) {
  require(!header.empty(), "a table needs a header");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    require(rows[i].size() == header.size(), "table row ", i, " has ", rows[i].size(),
            " cells, the header ", header.size());
  }
  Block b;
  b.kind = Block::Kind::kTable;
  b.header = std::move(header);
  b.rows = std::move(rows);
  blocks_.push_back(std::move(b));
}

void ReportDocument::figure(std::string caption, std::string image, std::string anchor) {
  require(!image.empty(), "figure '", caption, "' has no image");
  Block b;
  b.anchor = std::move(anchor);
  b.kind = Block::Kind::kFigure;
  b.text = std::move(caption);
  b.image = std::move(image);
  blocks_.push_back(std::move(b));
}

void ReportDocument::code(std::string text) {
  Block b;
  b.kind = Block::Kind::kCode;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

std::string ReportDocument::markdown() const {
  std::ostringstream out;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        // The explicit anchor: renderers derive heading ids differently from non-ASCII text.
        out << "<a id=\"" << b.anchor << "\"></a>\n\n"
            << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << b.text << "\n\n";
        break;
      case Block::Kind::kParagraph:
        out << b.text << "\n\n";
        break;
      case Block::Kind::kTable: {
        out << '|';
        for (const auto& h : b.header) out << ' ' << markdown_cell(h) << " |";
        out << "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) out << "---|";
        out << '\n';
        for (const auto& row : b.rows) {
          out << '|';
          for (const auto& cell : row) out << ' ' << markdown_cell(cell) << " |";
          out << '\n';
        }
        out << '\n';
        break;
      }
      case Block::Kind::kFigure:
        if (!b.anchor.empty()) out << "<a id=\"" << b.anchor << "\"></a>\n\n";
        out << "![" << markdown_cell(b.text) << "](" << b.image << ")\n\n*" << b.text << "*\n\n";
        break;
      case Block::Kind::kCode:
        out << "```\n"
            << b.text << (b.text.empty() || b.text.back() == '\n' ? "" : "\n") << "```\n\n";
        break;
    }
  }
  return out.str();
}

std::string ReportDocument::html(const std::string& report_dir, const std::string& title) const {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << html_escape(title)
      << "</title>\n<style>\nbody{font-family:sans-serif;max-width:1200px;margin:2em auto;"
         "line-height:1.4}\ntable{border-collapse:collapse;margin:1em 0}\n"
         "td,th{border:1px solid #bbb;padding:.25em .6em;text-align:left}\n"
         "th{background:#eee}\nimg{max-width:100%}\npre{background:#f6f6f6;padding:.8em;"
         "overflow-x:auto}\nfigcaption{font-style:italic}\n</style>\n</head>\n<body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        out << "<h" << b.level << " id=\"" << b.anchor << "\">" << inline_html(b.text) << "</h"
            << b.level << ">\n";
        break;
      case Block::Kind::kParagraph:
        out << "<p>" << inline_html(b.text) << "</p>\n";
        break;
      case Block::Kind::kTable:
        out << "<table>\n<tr>";
        for (const auto& h : b.header) out << "<th>" << inline_html(h) << "</th>";
        out << "</tr>\n";
        for (const auto& row : b.rows) {
          out << "<tr>";
          for (const auto& cell : row) out << "<td>" << inline_html(cell) << "</td>";
          out << "</tr>\n";
        }
        out << "</table>\n";
        break;
      case Block::Kind::kFigure: {
        const std::string path = (std::filesystem::path(report_dir) / b.image).string();
        require(std::filesystem::exists(path), "figure '", b.text, "': no image at '", path, "'");
        out << "<figure" << (b.anchor.empty() ? "" : " id=\"" + b.anchor + "\"") << "><img alt=\""
            << html_escape(b.image) << "\" src=\"data:image/png;base64," << base64(read_file(path))
            << "\"><figcaption>" << inline_html(b.text) << "</figcaption></figure>\n";
        break;
      }
      case Block::Kind::kCode:
        out << "<pre>" << html_escape(b.text) << "</pre>\n";
        break;
    }
  }
  out << "</body>\n</html>\n";
  return out.str();
}

std::string base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    const bool two = i + 1 < bytes.size();
    if (two) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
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

std::string anchor_of(const std::string& text) {
  std::string out;
  bool gap = false;
  for (char c : text) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    const bool upper = c >= 'A' && c <= 'Z';
    if (letter || upper) {
      if (gap && !out.empty()) out += '-';
      out += upper ? static_cast<char>(c - 'A' + 'a') : c;
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

std::string inline_html(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  // The closing marker after `from`, or npos.
  const auto closing = [&](const std::string& marker, std::size_t from) {
    const auto end = text.find(marker, from);
    return end == from ? std::string::npos : end;  // an empty span is no span
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '`') {
      const auto end = closing("`", i + 1);
      if (end != std::string::npos) {
        out += "<code>" + html_escape(text.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    } else if (c == '*' && text.compare(i, 2, "**") == 0) {
      const auto end = closing("**", i + 2);
      if (end != std::string::npos) {
        out += "<strong>" + inline_html(text.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    } else if (c == '*' && i + 1 < text.size() && text[i + 1] != ' ') {
      const auto end = closing("*", i + 1);
      if (end != std::string::npos && text[end - 1] != ' ') {
        out += "<em>" + inline_html(text.substr(i + 1, end - i - 1)) + "</em>";
        i = end + 1;
        continue;
      }
    } else if (c == '[') {
      const auto close = text.find("](", i + 1);
      const auto end = close == std::string::npos ? close : text.find(')', close + 2);
      if (end != std::string::npos && text.find('\n', i) > end) {
        out += "<a href=\"" + html_escape(text.substr(close + 2, end - close - 2)) + "\">" +
               inline_html(text.substr(i + 1, close - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += html_escape(std::string(1, c));
    ++i;
  }
  return out;
}

}  // namespace ilosa::report
