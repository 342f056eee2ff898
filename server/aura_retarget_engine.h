// The production RetargetSessionEngine (the interface: retarget_engine.h) behind the Retarget
// stream: one RetargetSession per stream (core/retarget), with source actors that are
// registered characters or bodies fitted to a described skeleton, and capture-rig joint
// positions fitted to poses per frame.
#pragma once

#include <memory>

#include "server/character_registry.h"
#include "server/retarget_engine.h"

namespace aura::server {

// Shared by every stream of a server: the registry, and the body model and family template
// needed to fit source bodies to described skeletons (built on first use, then reused).
class SourceBodyFactory;

// The factory AuraServer uses in production (server/main.cc).
EngineFactory AuraEngineFactory(std::shared_ptr<const CharacterRegistry> registry);

}  // namespace aura::server
