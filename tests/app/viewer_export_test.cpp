// `mamp view --export`: one HTML file holding the page, its style, its script and the state, that
// refers to nothing outside itself (tests/browser/exported_page_test.py opens it in Chromium).
#include "viewer/static_page.h"

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"
#include "viewer/viewer_session.h"

namespace mamp::viewer {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The JSON inside <script id="mamp-data" ...>...</script>.
json embeddedState(const std::string& page) {
  const std::string open = "<script id=\"mamp-data\" type=\"application/json\">";
  const auto begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = page.find("</script>", begin);
  return json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST(ViewerExport, ThePageInlinesEverythingAndLoadsNothing) {
  Scene scene = loadScene(test::sourcePath("scenes/one_arm.yaml"));
  // A name that would end the script element if it were inlined as it is.
  scene.objects[0].name = "</script><script>alert(1)</script>";
  ViewerSession session(scene, sequencing::PipelineConfig{});
  const json state = session.state();
  const std::string page = staticPage(state);
  EXPECT_THAT(page, HasSubstr("function armJoints"));  // the script
  EXPECT_THAT(page, HasSubstr("<style>"));
  for (const char* outside : {"src=", "href=", "<link", "url(", "@import", "http:", "https:"})
    EXPECT_THAT(page, Not(HasSubstr(outside))) << outside;
  // Every '<' of the state is escaped: the data element holds none.
  const auto data = page.find("application/json\">");
  ASSERT_NE(data, std::string::npos);
  EXPECT_EQ(page.find('<', data), page.find("</script>", data));
  EXPECT_THAT(page, Not(HasSubstr("alert(1)</script>")));
  EXPECT_EQ(embeddedState(page), state);
}

TEST(ViewerExport, TheCommandWritesTheFileWithThePlanAndServesNothing) {
  const std::string dir = test::temporaryDirectory();
  const std::string scene = test::sourcePath("scenes/one_arm.yaml");
  ASSERT_EQ(test::runMamp("plan '" + scene + "' -o '" + dir + "/plan.json'").exitCode, 0);
  const auto exported = test::runMamp("view '" + scene + "' --plan '" + dir +
                                      "/plan.json' --export '" + dir + "/plan.html'");
  ASSERT_EQ(exported.exitCode, 0) << exported.output;
  EXPECT_THAT(exported.output, HasSubstr("wrote " + dir + "/plan.html"));
  EXPECT_THAT(exported.output, Not(HasSubstr("open http")));
  const json state = embeddedState(readFile(dir + "/plan.html"));
  EXPECT_EQ(state["scene"]["name"], "one_arm");
  EXPECT_EQ(state["plan"]["format"], "mamp-plan/1");
  const json plan = json::parse(readFile(dir + "/plan.json"));
  EXPECT_EQ(state["plan"]["sequence"], plan["sequence"]);
  EXPECT_EQ(state["plan"]["frames"].size(), plan["frames"].size());

  const auto badSuffix = test::runMamp("view '" + scene + "' --export '" + dir + "/plan.htm'");
  EXPECT_EQ(badSuffix.exitCode, 2) << badSuffix.output;
  const auto noFolder = test::runMamp("view '" + scene + "' --export /nonexistent/dir/p.html");
  EXPECT_EQ(noFolder.exitCode, 2) << noFolder.output;
}

}  // namespace
}  // namespace mamp::viewer
