// The dense features' registry (features/dense_feature.h): one line per feature,
//   PMVS_DENSE_FEATURE(name, function, law, description)
// the function defined in the file named in the comment.
PMVS_DENSE_FEATURE(luminance, DenseLuminance, "luminance", "every pixel's intensity inside the border (Collewet & Marchand 2011, eq. 12-13)")  // luminance.cc
PMVS_DENSE_FEATURE(gaussian_mixture, DenseGaussianMixture, "pgm", "the image filtered by a Gaussian of spread lambda, sampled on a grid (Crombez et al. 2019)")  // gaussian_mixture.cc
PMVS_DENSE_FEATURE(orthogonal_moments, DenseOrthogonalMoments, "dom", "discrete orthogonal moments t_n(u) t_m(v), n + m <= order, of one family (Chen et al. 2023)")  // orthogonal_interaction.cc
