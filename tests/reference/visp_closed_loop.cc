#include "visp_closed_loop.h"

#include <cmath>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMomentCommon.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPlane.h>
#include <visp3/io/vpImageIo.h>
#include <visp3/robot/vpImageSimulator.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/visual_features/vpFeatureMomentCommon.h>
#include <visp3/vs/vpServo.h>

#include "core/pose.h"

namespace pmvs::reference {
namespace {

vpHomogeneousMatrix ToVisp(const Eigen::Isometry3d& T) {
  vpHomogeneousMatrix M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M[r][c] = T.linear()(r, c);
    M[r][3] = T.translation()(r);
  }
  return M;
}

Eigen::Isometry3d FromVisp(const vpHomogeneousMatrix& M) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = M[r][c];
    T.translation()(r) = M[r][3];
  }
  return T;
}

// 1/Z = A x + B y + C of the target plane (its z = 0) seen from cMo.
void PlaneAbc(const vpHomogeneousMatrix& cMo, double* A, double* B, double* C) {
  vpPlane pl;
  pl.setABCD(0, 0, 1.0, 0);
  pl.changeFrame(cMo);
  *A = -pl.getA() / pl.getD();
  *B = -pl.getB() / pl.getD();
  *C = -pl.getC() / pl.getD();
}

struct Renderer {
  Renderer(const VispLoopOptions& o) : I(o.height, o.width, 0) {
    vpImage<unsigned char> tex;
    vpImageIo::read(tex, o.texture);
    const double w = o.target_width_m, h = w * tex.getHeight() / tex.getWidth();
    // Corners in the target frame (x along the texture's columns, y down its rows): top left,
    // top right, bottom right, bottom left, the order vpImageSimulator::init expects.
    const double xy[4][2] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
    vpColVector X[4];
    for (int i = 0; i < 4; ++i) {
      X[i].resize(3);
      X[i][0] = xy[i][0], X[i][1] = xy[i][1], X[i][2] = 0;
    }
    sim.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    sim.init(tex, X);
    const double f = (o.height / 2.0) / std::tan(o.fovy_deg * M_PI / 360);
    cam.initPersProjWithoutDistortion(f, f, (o.width - 1) / 2.0, (o.height - 1) / 2.0);
  }
  const vpImage<unsigned char>& Render(const vpHomogeneousMatrix& cMo) {
    I = 0;
    sim.setCameraPosition(cMo);
    sim.getImage(I, cam);
    return I;
  }
  vpImageSimulator sim;
  vpCameraParameters cam;
  vpImage<unsigned char> I;
};

vpMomentObject Moments(const vpImage<unsigned char>& I, const vpCameraParameters& cam) {
  vpMomentObject obj(6);  // ViSP's order for servoing (the C-invariants' L needs 6)
  obj.setType(vpMomentObject::DENSE_FULL_OBJECT);
  obj.flg_normalize_intensity = true;
  obj.fromImage(I, cam, vpMomentObject::BLACK, /*normalize_with_pix_size=*/true);
  return obj;
}

}  // namespace

VispLoopResult RunVispMomentServo(const VispLoopOptions& o, const Eigen::Vector3d& dT,
                                  const Eigen::Vector3d& dR_deg) {
  const double k = M_PI / 180;
  Eigen::Isometry3d cd_T_o = Eigen::Isometry3d::Identity();
  cd_T_o.linear() = RotationXYZ(0, 0, o.rz_star_deg * k);
  cd_T_o.translation() << 0, 0, o.zstar_m;
  Eigen::Isometry3d c_T_o = cd_T_o;
  c_T_o.linear() = RotationXYZ(dR_deg(0) * k, dR_deg(1) * k, dR_deg(2) * k) * cd_T_o.linear();
  c_T_o.translation() += dT;

  Renderer render(o);
  const vpHomogeneousMatrix cdMo = ToVisp(cd_T_o);
  vpMomentObject dst = Moments(render.Render(cdMo), render.cam);
  vpMomentCommon mdb_cur(vpMomentCommon::getSurface(dst), vpMomentCommon::getMu3(dst),
                         vpMomentCommon::getAlpha(dst), o.zstar_m);
  vpMomentCommon mdb_dst(vpMomentCommon::getSurface(dst), vpMomentCommon::getMu3(dst),
                         vpMomentCommon::getAlpha(dst), o.zstar_m);
  vpFeatureMomentCommon f_cur(mdb_cur), f_dst(mdb_dst);
  mdb_dst.updateAll(dst);
  double A = 0, B = 0, C = 0;
  PlaneAbc(cdMo, &A, &B, &C);
  f_dst.updateAll(A, B, C);

  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::DESIRED);
  task.setLambda(o.lambda);
  task.addFeature(f_cur.getFeatureGravityNormalized(), f_dst.getFeatureGravityNormalized());
  task.addFeature(f_cur.getFeatureAn(), f_dst.getFeatureAn());
  task.addFeature(f_cur.getFeatureCInvariant(), f_dst.getFeatureCInvariant(),
                  vpFeatureMomentCInvariant::selectSx() | vpFeatureMomentCInvariant::selectSy());
  task.addFeature(f_cur.getFeatureAlpha(), f_dst.getFeatureAlpha());

  vpSimulatorCamera robot;
  robot.setSamplingTime(1.0 / o.rate_hz);
  const vpHomogeneousMatrix wMo;  // the world frame is the target's
  robot.setPosition(wMo * ToVisp(c_T_o).inverse());

  VispLoopResult res;
  vpHomogeneousMatrix cMo;
  for (int it = 0; it < o.max_iterations; ++it) {
    cMo = robot.getPosition().inverse() * wMo;
    vpMomentObject obj = Moments(render.Render(cMo), render.cam);
    if (!(obj.get(0, 0) > 0)) {
      res.target_lost = true;
      break;
    }
    mdb_cur.updateAll(obj);
    PlaneAbc(cMo, &A, &B, &C);
    f_cur.updateAll(A, B, C);
    const vpColVector v = task.computeControlLaw();
    const double e = std::sqrt(task.getError().sumSquare());
    res.error_norm.push_back(e);
    res.iterations = it + 1;
    if (res.iterations_to_1e3 < 0 && e < 1e-3) res.iterations_to_1e3 = it;
    if (e < o.stop_error) break;
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  }
  res.final_error = res.error_norm.empty() ? NAN : res.error_norm.back();
  const Eigen::Isometry3d cd_T_c = cd_T_o * FromVisp(cMo).inverse();
  res.final_translation_mm = cd_T_c.translation().norm() * 1000;
  res.final_rotation_deg = ThetaU(cd_T_c.linear()).norm() / k;
  return res;
}

}  // namespace pmvs::reference
