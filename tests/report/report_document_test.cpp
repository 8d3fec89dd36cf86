// The report's document writer: Markdown tables and figures, the HTML with embedded images,
// base64 on the RFC 4648 test vectors.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "report/report_document.hpp"

namespace ilosa::report {
namespace {

TEST(ReportDocument, Base64MatchesTheRfcTestVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(ReportDocument, MarkdownTablesEscapePipesAndFiguresLink) {
  ReportDocument doc;
  doc.heading("Results", 1);
  doc.table({"variant", "value"}, {{"a|b", "1 ± 0"}});
  doc.figure("Fig. 2: field", "figures/fig2.png");
  const std::string md = doc.markdown();
  EXPECT_NE(md.find("# Results\n"), std::string::npos);
  EXPECT_NE(md.find("| variant | value |\n|---|---|\n| a\\|b | 1 ± 0 |"), std::string::npos);
  EXPECT_NE(md.find("![Fig. 2: field](figures/fig2.png)"), std::string::npos);
  EXPECT_THROW(doc.table({"a", "b"}, {{"only one"}}), InvalidInput);
}

TEST(ReportDocument, HtmlEmbedsTheImageAndEscapesText) {
  const auto dir = std::filesystem::temp_directory_path() / "ilosa_report_document_test";
  std::filesystem::create_directories(dir / "figures");
  write_file_atomically((dir / "figures" / "a.png").string(), "foobar");
  ReportDocument doc;
  doc.paragraph("x < y & z");
  doc.figure("caption", "figures/a.png");
  const std::string html = doc.html(dir.string(), "t");
  EXPECT_NE(html.find("<p>x &lt; y &amp; z</p>"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,Zm9vYmFy\""), std::string::npos);
  ReportDocument missing;
  missing.figure("gone", "figures/none.png");
  EXPECT_THROW(missing.html(dir.string(), "t"), InvalidInput);
  std::filesystem::remove_all(dir);
}

TEST(ReportDocument, HtmlRendersInlineCodeEmphasisAndLinksToAnchors) {
  ReportDocument doc;
  doc.heading("Table II: unplugging, A′ (prior on/off)");
  doc.paragraph(
      "Config `experiments/A2.yaml` is *taught once*, **not** twice; see [II](#table-ii).");
  doc.table({"`key`"}, {{"3 * 4 and a lone ` stay"}});
  const std::string html = doc.html(".", "t");
  EXPECT_NE(html.find("<h2 id=\"table-ii-unplugging-a-prior-on-off\">"), std::string::npos);
  EXPECT_NE(html.find("Config <code>experiments/A2.yaml</code> is <em>taught once</em>, "
                      "<strong>not</strong> twice; see <a href=\"#table-ii\">II</a>."),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<th><code>key</code></th>"), std::string::npos);
  EXPECT_NE(html.find("<td>3 * 4 and a lone ` stay</td>"), std::string::npos);
  EXPECT_EQ(html.find('`'), html.find("lone `") + 5);  // no other backtick left in the HTML
  // The Markdown defines the same anchor explicitly.
  EXPECT_NE(doc.markdown().find("<a id=\"table-ii-unplugging-a-prior-on-off\"></a>"),
            std::string::npos);
}

}  // namespace
}  // namespace ilosa::report
