// aura-load's output: one JSON object (machine-readable, for CI and the closing notes) and the
// same figures as a human-readable table.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "clients/load/load_run.h"

namespace aura::load {

nlohmann::json LoadJson(const LoadPlan& plan, const std::string& target, const std::string& scene,
                        const LoadResult& result);
std::string LoadTable(const nlohmann::json& report);

}  // namespace aura::load
