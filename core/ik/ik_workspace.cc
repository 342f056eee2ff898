#include "core/ik/ik_workspace.h"

namespace aura::ik {

IkWorkspace::IkWorkspace(int num_parameters) {
  normal.Resize(num_parameters);
  trial_normal.Resize(0);  // cost only: never touches H or g
  lm.Resize(num_parameters);
}

}  // namespace aura::ik
