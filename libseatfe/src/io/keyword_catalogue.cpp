// The keyword catalogue for `seatfe solve --keywords` and the user guide's table
// (docs/user-guide.md, "Supported keywords"): the registry's keywords (io/keywords/), and the
// keywords of body models the reader refuses by name, with the reason.
#include <map>
#include <string>

#include "io/keywords/registry.hpp"
#include "seatfe/io/keyword_reader.hpp"

namespace seatfe::io {

namespace {
// keywords, or families (a name ending in '_'), that human body models use and that the
// reader refuses, with the reason and what to do instead
const std::map<std::string, std::string>& refusals() {
  static const std::map<std::string, std::string> r = {
      {"CONSTRAINED_JOINT_",
       "joints by coincident node pairs are not available; model a joint "
       "as *ELEMENT_BEAM (*SECTION_BEAM ELFORM 6, *MAT_066 or *MAT_067) "
       "between *MAT_RIGID parts"},
      {"CONTACT_TIED_",
       "tied interfaces are not available; merge the nodes, join rigid parts "
       "by *CONSTRAINED_RIGID_BODIES, or use "
       "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK (OPTION 4)"},
      {"CONTACT_", "the interfaces read are *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE[_TIEBREAK][_ID]"},
      {"INCLUDE_TRANSFORM",
       "id offsets and transformed coordinates of an include are not "
       "applied; renumber and place the include with its pre-processor"},
      {"DEFINE_TRANSFORMATION",
       "transformations serve *INCLUDE_TRANSFORM and *NODE_TRANSFORM, "
       "which are not applied"},
      {"NODE_TRANSFORM", "transformed nodes are not applied"},
      {"INCLUDE_", "only *INCLUDE, *INCLUDE_PATH and *INCLUDE_PATH_RELATIVE are read"},
      {"DEFINE_COORDINATE_", "local coordinate systems are not available (every CID must be 0)"},
      {"MAT_",
       "the materials read are MAT_ELASTIC, MAT_HYPERELASTIC_RUBBER, "
       "MAT_LOW_DENSITY_FOAM, MAT_RIGID and the discrete beams MAT_066 and MAT_067"},
      {"SECTION_", "the sections read are SECTION_SOLID, SECTION_SHELL and SECTION_BEAM"},
      {"ELEMENT_", "the elements read are ELEMENT_SOLID, ELEMENT_SHELL and ELEMENT_BEAM"},
      {"DATABASE_", "output requests are not read: seatfe writes VTU states and summary.json"},
      {"SET_", "the sets read are of nodes, parts and segments"},
  };
  return r;
}
}  // namespace

std::string refusal_reason(const std::string& keyword) {
  std::string best, why;
  for (const auto& [k, v] : refusals()) {
    const bool family = k.back() == '_';
    if ((family ? keyword.rfind(k, 0) == 0 : keyword == k) && k.size() > best.size()) {
      best = k;
      why = v;
    }
  }
  return why;
}

std::vector<KeywordEntry> keyword_catalogue() {
  std::vector<KeywordEntry> out;
  for (const auto& k : keywords::registry()) out.push_back({k.name, k.cards, k.title, false});
  for (const auto& [k, v] : refusals())
    out.push_back({k.back() == '_' ? k + "*" : k, v, false, true});
  return out;
}

}  // namespace seatfe::io
