#include "study/study_manifest.hpp"

#include <nlohmann/json.hpp>

#include "core/build_info.hpp"
#include "files/atomic_file.hpp"

namespace finepack {

void write_study_manifest(const std::filesystem::path& study_dir, const Study& study,
                          const std::vector<Override>& extra) {
  using nlohmann::json;
  auto pairs = [](const std::vector<Override>& overrides) {
    json out = json::array();
    for (const Override& o : overrides) out.push_back({o.key, o.value});
    return out;
  };
  json m;
  m["study"] = study.name;
  m["build"] = build_description();
  m["base_file"] = study.base_file.empty() ? json(nullptr) : json(study.base_file);
  m["set"] = pairs(extra);
  m["cases"] = json::array();
  m["seeds"] = study.seeds;
  for (const StudyCase& c : study.cases) {
    m["cases"].push_back(
        {{"name", c.name}, {"group", group_of(c)}, {"overrides", pairs(c.overrides)}});
  }
  write_file_atomically(study_dir / "study.json", m.dump(2) + "\n");
}

}  // namespace finepack
