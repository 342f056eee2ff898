// The subcommands of aura-build; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace aura::tools {

struct CastArgs {
  std::string out_dir;
  bool json = false;
  std::string summary_path;  // "" or a file to write the JSON summary to
  double offset_m = 0;       // 0: the AuraOptions default
};

struct FamilyArgs {
  std::vector<std::string> gltf_paths;
  std::string out_dir;
  std::string joint_map;
  bool json = false;
  std::string summary_path;
  double offset_m = 0;
};

int RunCast(const CastArgs& args);
int RunFamily(const FamilyArgs& args);
int RunExport(const std::string& asset, const std::string& prefix);
int RunInspect(const std::string& asset, bool json);

}  // namespace aura::tools
