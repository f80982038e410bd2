// The viewer's page (HTML, JavaScript, CSS from app/viewer/assets/), compiled into the program
// so that `mamp view` needs no installed files.
#pragma once

#include <string_view>
#include <vector>

namespace mamp::viewer {

struct Asset {
  std::string_view name;  // file name, e.g. "viewer.js"
  std::string_view content;
};

const std::vector<Asset>& viewerAssets();

}  // namespace mamp::viewer
