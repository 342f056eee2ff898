// Builds the built-in cast (core/body BuiltInCast()) into an asset directory, the way
// `aura-build cast --out DIR` does, so that a fresh server can start with one command.
#pragma once

#include <string>

#include "absl/status/status.h"

namespace aura::server {

// Builds the body model, the "builtin" family template and every cast member, and saves each
// as DIR/<name>.aura (creating DIR). Progress goes to spdlog. Takes minutes and needs the
// `tetgen` program on PATH.
absl::Status BuildBuiltInCast(const std::string& dir);

}  // namespace aura::server
