// The servo-law registry: one line per law, defined in the file named in the comment:
//   PMVS_LAW(name, factory, params_key, params, variants, description)
// servo.law: <name> selects it; factory(const ServoConfig&) makes it. A law with parameters owns
// the block servo.<params_key>: params() returns it at its defaults (LawParamsOf<T>, T with its own
// Fields, in the law's file; control/law_params.h). A law without one says "", NoLawParams.
// variants: a key of that block with a closed set of names, each of which is a variant of the law
// that campaigns, scripts and tests run beside its default (control/law_variants.h); "" for none.
PMVS_LAW(moments, MakeMomentsLaw, "moments", MomentsLawParams, "", "photometric moments, v = -lambda pinv(L) (s - s*) (eq. 35)")  // moments_law.cc
PMVS_LAW(luminance, MakeLuminanceLaw, "luminance", LuminanceLawParams, "", "pure luminance, Levenberg-Marquardt (Collewet & Marchand 2011)")  // luminance_law.cc
PMVS_LAW(hybrid, MakeHybridLaw, "hybrid", HybridLawParams, "", "moments, then luminance near convergence (the paper's advice)")  // hybrid_law.cc
PMVS_LAW(weighted_moments, MakeWeightedMomentsLaw, "weighted", WeightedMomentsLawParams, "", "weighted photometric moments, w = exp(-K r^4) vanishing at the border: the target may cross it")  // weighted_moments_law.cc
PMVS_LAW(pgm, MakePgmLaw, "pgm", PgmLawParams, "spread", "photometric Gaussian mixtures, the spread fixed or driven by the law (Crombez et al. 2019)")  // pgm_law.cc
PMVS_LAW(dom, MakeDomLaw, "dom", DomLawParams, "family", "discrete orthogonal moments: Tchebichef, Krawtchouk or Hahn, the order rising as the error falls (Chen et al. 2023)")  // dom_law.cc
