// The servo-law registry: one line per law, PMVS_LAW(name, factory, description), defined in the
// file named in the comment.
PMVS_LAW(moments, MakeMomentsLaw, "photometric moments, v = -lambda pinv(L) (s - s*) (eq. 35)")  // moments_law.cc
PMVS_LAW(luminance, MakeLuminanceLaw, "pure luminance, Levenberg-Marquardt (Collewet & Marchand 2011)")  // luminance_law.cc
PMVS_LAW(hybrid, MakeHybridLaw, "moments, then luminance near convergence (the paper's advice)")  // hybrid_law.cc
PMVS_LAW(weighted_moments, MakeWeightedMomentsLaw, "weighted photometric moments, w = exp(-K r^4) vanishing at the border: the target may cross it")  // weighted_moments_law.cc
