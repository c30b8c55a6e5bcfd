// The registry joined from the families' lists, checked once: no name twice.
#include "io/keywords/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace seatfe::io::keywords {

const std::vector<Keyword>& registry() {
  static const std::vector<Keyword> all = [] {
    std::vector<Keyword> r;
    for (auto family : {deck_keywords, controls_keywords, curves_keywords, materials_keywords,
                        parts_sections_keywords, nodes_elements_keywords, sets_keywords,
                        boundaries_loads_keywords, contacts_walls_keywords, constraints_keywords})
      for (Keyword& k : family()) r.push_back(std::move(k));
    std::sort(r.begin(), r.end(),
              [](const Keyword& a, const Keyword& b) { return a.name < b.name; });
    for (std::size_t i = 1; i < r.size(); ++i)
      if (r[i].name == r[i - 1].name)
        throw std::logic_error("keyword *" + r[i].name + " registered twice");
    return r;
  }();
  return all;
}

const Keyword* find(const std::string& name) {
  const auto& r = registry();
  const auto it = std::lower_bound(
      r.begin(), r.end(), name, [](const Keyword& k, const std::string& n) { return k.name < n; });
  return it != r.end() && it->name == name ? &*it : nullptr;
}

}  // namespace seatfe::io::keywords
