// Initial poses drawn one at a time from a campaign sampler (campaign_plan.h SamplePoses: the
// same shells, kinds and poses as a campaign with that `sampler:` block), for runs that start
// again and again, as pmvs.Session's resets do (docs/python.md, "Training"). Each draw picks one
// of the sampler's shells * per_shell poses, uniformly, with a std::mt19937_64 seeded by Seed()
// (the sampler's own seed until then) and our own uniform transform, so a seed gives the same
// poses on every machine.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "campaign/campaign_plan.h"

namespace pmvs::campaign {

class PoseSampler {
 public:
  explicit PoseSampler(const SamplerConfig& config);
  void Seed(std::uint64_t seed);
  const PoseSample& Next();
  const std::vector<PoseSample>& poses() const { return poses_; }

 private:
  std::vector<PoseSample> poses_;
  std::mt19937_64 rng_;
};

}  // namespace pmvs::campaign
