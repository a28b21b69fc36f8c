#include "campaign/pose_sampler.h"

#include <algorithm>

namespace pmvs::campaign {

PoseSampler::PoseSampler(const SamplerConfig& config)
    : poses_(SamplePoses(config)), rng_(config.seed) {}

void PoseSampler::Seed(std::uint64_t seed) { rng_.seed(seed); }

const PoseSample& PoseSampler::Next() {
  // [0, 1) from the top 53 bits, as campaign_plan.cc draws: the same index on every machine.
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  const std::size_t i = std::min(poses_.size() - 1, static_cast<std::size_t>(u * poses_.size()));
  return poses_[i];
}

}  // namespace pmvs::campaign
