// The viewer's page as one self-contained HTML file (`mamp view --export`): the style, the script
// and the session's state (scene, checks, plan) inlined, so that it plays the plan from file://
// with nothing else, and loads nothing from anywhere.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mamp::viewer {

/// The page with `state` (ViewerSession::state()) embedded; the script then runs without a
/// server: drawing, playback, events and saving the plan, but no editing or planning.
std::string staticPage(const nlohmann::json& state);

}  // namespace mamp::viewer
