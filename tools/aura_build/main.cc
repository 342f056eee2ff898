// aura-build: builds character assets (bodies + aura meshes) and inspects or exports them.
//
//   aura-build cast --out DIR [--json] [--threads N]      the built-in cast
//   aura-build family --gltf A.glb B.glb ... --out DIR    a glTF family sharing one topology
//   aura-build export ASSET --out PREFIX                  OBJ, TetGen .node/.ele, skeleton JSON
//   aura-build inspect ASSET [--json]                     the summary of one asset
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "tools/aura_build/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"aura-build: builds Aura character assets (skins, aura meshes) and inspects them"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);

  aura::tools::CastArgs cast;
  CLI::App* cast_cmd = app.add_subcommand("cast", "build the built-in cast into DIR");
  cast_cmd->add_option("--out", cast.out_dir, "output directory (created if missing)")
      ->required();
  cast_cmd->add_flag("--json", cast.json, "print a JSON summary on stdout");
  cast_cmd->add_option("--summary", cast.summary_path, "also write the JSON summary to this file");
  cast_cmd->add_option("--offset", cast.offset_m, "aura offset distance d, metres")
      ->check(CLI::Range(0.03, 0.5));

  aura::tools::FamilyArgs family;
  CLI::App* family_cmd =
      app.add_subcommand("family", "build characters from rigged glTF files of one topology");
  family_cmd->add_option("--gltf", family.gltf_paths,
                         "glTF 2.0 files (.glb/.gltf); the first is the family template")
      ->required()
      ->check(CLI::ExistingFile);
  family_cmd->add_option("--out", family.out_dir, "output directory")->required();
  family_cmd->add_option("--joint-map", family.joint_map,
                         "joint name map file for rigs without a built-in table")
      ->check(CLI::ExistingFile);
  family_cmd->add_flag("--json", family.json, "print a JSON summary on stdout");
  family_cmd->add_option("--summary", family.summary_path,
                         "also write the JSON summary to this file");
  family_cmd->add_option("--offset", family.offset_m, "aura offset distance d, metres")
      ->check(CLI::Range(0.03, 0.5));

  std::string export_asset, export_prefix;
  CLI::App* export_cmd = app.add_subcommand("export", "write an asset as OBJ, .node/.ele, JSON");
  export_cmd->add_option("asset", export_asset, "a .aura asset file")
      ->required()
      ->check(CLI::ExistingFile);
  export_cmd->add_option("--out", export_prefix, "output path prefix")->required();

  std::string inspect_asset;
  bool inspect_json = false;
  CLI::App* inspect_cmd = app.add_subcommand("inspect", "print the summary of an asset");
  inspect_cmd->add_option("asset", inspect_asset, "a .aura asset file")
      ->required()
      ->check(CLI::ExistingFile);
  inspect_cmd->add_flag("--json", inspect_json, "print JSON");

  CLI11_PARSE(app, argc, argv);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) {
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  }
  if (*cast_cmd) return aura::tools::RunCast(cast);
  if (*family_cmd) return aura::tools::RunFamily(family);
  if (*export_cmd) return aura::tools::RunExport(export_asset, export_prefix);
  if (*inspect_cmd) return aura::tools::RunInspect(inspect_asset, inspect_json);
  return 2;
}
