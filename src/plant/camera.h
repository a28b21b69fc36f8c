// The plant's camera (docs/architecture.md, "The plant"): what it renders and how it projects.
// A plant is also a carrier (carrier.h) and a world (world.h); servo_plant.h joins the three.
#pragma once
#include <string>

#include "core/image.h"
#include "core/intrinsics.h"

namespace pmvs {

class PlantCamera {
 public:
  virtual ~PlantCamera() = default;

  // The rendered camera's true intrinsics.
  virtual const Intrinsics& intrinsics() const = 0;
  // The camera image, gray 0..255, row 0 at the top; and in colour (the ray-cast plant's is its
  // gray image on three channels).
  virtual GrayImage RenderGray() = 0;
  virtual RgbImage RenderRgb() = 0;
  // The camera image and, from the same render, its metric depth (docs/architecture.md, "Depth"):
  // Z in metres along the optical axis at each pixel centre, 0 where nothing is seen (the MuJoCo
  // plants: MuJoCo's depth buffer converted with the model's znear and zfar, the far plane
  // reading 0; the ray-cast plant: the plane's analytic depth). *gray is what RenderGray gives.
  virtual void RenderGrayDepth(GrayImage* gray, DepthImage* depth) = 0;
  // --video: the external view, or false when the plant has none (then nothing is written).
  virtual bool HasOverview() const { return false; }
  virtual RgbImage RenderOverview() { return RgbImage(); }
  // What renders, for summary.json ("gl").
  virtual std::string RendererDescription() const = 0;
};

}  // namespace pmvs
