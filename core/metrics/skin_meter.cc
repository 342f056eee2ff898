#include "core/metrics/skin_meter.h"

namespace aura::metrics {

SkinMeter::SkinMeter(const TriMesh& source_a, const TriMesh& source_b, const TriMesh& target_a,
                     const TriMesh& target_b, const ContactThresholds& thresholds)
    : skins_{PosedSkin(source_a), PosedSkin(source_b), PosedSkin(target_a), PosedSkin(target_b)},
      thresholds_(thresholds) {}

SkinFrameFigures SkinMeter::Measure(const Vertices& source_a, const Vertices& source_b,
                                    const Vertices& target_a, const Vertices& target_b) {
  skins_[0].Update(source_a);
  skins_[1].Update(source_b);
  skins_[2].Update(target_a);
  skins_[3].Update(target_b);
  ComputePairDistances(&skins_[0], &skins_[1], thresholds_.source_m, &source_);
  ComputePairDistances(&skins_[2], &skins_[3], thresholds_.target_m, &target_);
  SkinFrameFigures figures;
  figures.source_penetration = PenetrationFromDistances(source_);
  figures.target_penetration = PenetrationFromDistances(target_);
  figures.contacts = CountPreservedContacts(source_, target_, thresholds_);
  return figures;
}

}  // namespace aura::metrics
