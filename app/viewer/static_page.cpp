#include "viewer/static_page.h"

#include <stdexcept>
#include <string_view>

#include "viewer/viewer_assets.h"

namespace mamp::viewer {

namespace {

std::string_view asset(std::string_view name) {
  for (const Asset& a : viewerAssets())
    if (a.name == name) return a.content;
  throw std::logic_error("the viewer has no asset " + std::string(name));
}

void replaceOnce(std::string& text, std::string_view what, const std::string& with) {
  const auto at = text.find(what);
  if (at == std::string::npos || text.find(what, at + 1) != std::string::npos)
    throw std::logic_error("index.html must hold '" + std::string(what) + "' exactly once");
  text.replace(at, what.size(), with);
}

// Inlined text must not end its element early.
std::string inlined(std::string_view text, std::string_view closing) {
  if (text.find(closing) != std::string_view::npos || text.find("<!--") != std::string_view::npos)
    throw std::logic_error("an inlined viewer asset holds " + std::string(closing) + " or <!--");
  return std::string(text);
}

}  // namespace

std::string staticPage(const nlohmann::json& state) {
  // '<' occurs in JSON only inside strings, where \u003c means the same: no name can close the
  // script element.
  std::string data;
  for (const char c : state.dump()) {
    if (c == '<')
      data += "\\u003c";
    else
      data += c;
  }
  std::string page(asset("index.html"));
  replaceOnce(page, "<link rel=\"stylesheet\" href=\"/viewer.css\">",
              "<style>\n" + inlined(asset("viewer.css"), "</style") + "</style>");
  replaceOnce(page, "<script src=\"/viewer.js\"></script>",
              "<script id=\"mamp-data\" type=\"application/json\">" + data +
                  "</script>\n<script>\n" + inlined(asset("viewer.js"), "</script") + "</script>");
  return page;
}

}  // namespace mamp::viewer
