#include "mamp/core/scene.h"

namespace mamp {

namespace {
template <typename T>
int indexByName(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int Scene::armIndex(const std::string& armName) const {
  return indexByName(arms, armName);
}
int Scene::objectIndex(const std::string& objectName) const {
  return indexByName(objects, objectName);
}

}  // namespace mamp
