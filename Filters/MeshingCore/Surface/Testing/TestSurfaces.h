#pragma once
// Analytic surfaces for the tests, with exact derivatives.
#include "ParametricSurface.h"

#include <cmath>

namespace afm::test
{

/// The plane z = 0 with (u, v) = (x, y).
class Plane : public ParametricSurface
{
public:
  Eigen::Vector3d point(double u, double v) const override { return { u, v, 0 }; }
  SurfaceDerivatives derivatives(double, double) const override
  {
    return { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0) };
  }
  double uMin() const override { return -10; }
  double uMax() const override { return 10; }
  double vMin() const override { return -10; }
  double vMax() const override { return 10; }
};

/// Cylinder of radius r around z: u the angle (period 2 pi), v the height.
class Cylinder : public ParametricSurface
{
public:
  explicit Cylinder(double r)
    : r_(r)
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    return { r_ * std::cos(u), r_ * std::sin(u), v };
  }
  SurfaceDerivatives derivatives(double u, double) const override
  {
    return { Eigen::Vector3d(-r_ * std::sin(u), r_ * std::cos(u), 0), Eigen::Vector3d(0, 0, 1) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 2 * M_PI; }
  double vMin() const override { return -100; }
  double vMax() const override { return 100; }
  double uPeriod() const override { return 2 * M_PI; }

private:
  double r_;
};

/// Sphere of radius r: u longitude (period 2 pi), v latitude in [-pi/2, pi/2] (poles at the ends).
class Sphere : public ParametricSurface
{
public:
  explicit Sphere(double r)
    : r_(r)
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    return r_ * Eigen::Vector3d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    return { r_ * Eigen::Vector3d(-std::cos(v) * std::sin(u), std::cos(v) * std::cos(u), 0),
             r_ * Eigen::Vector3d(
                    -std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v)) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 2 * M_PI; }
  double vMin() const override { return -M_PI / 2; }
  double vMax() const override { return M_PI / 2; }
  double uPeriod() const override { return 2 * M_PI; }

private:
  double r_;
};

/// Torus with major radius R and minor radius r, periodic in both parameters.
class Torus : public ParametricSurface
{
public:
  Torus(double major, double minor)
    : R_(major)
    , r_(minor)
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    const double w = R_ + r_ * std::cos(v);
    return { w * std::cos(u), w * std::sin(u), r_ * std::sin(v) };
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    const double w = R_ + r_ * std::cos(v);
    return { Eigen::Vector3d(-w * std::sin(u), w * std::cos(u), 0),
             Eigen::Vector3d(-r_ * std::sin(v) * std::cos(u),
                             -r_ * std::sin(v) * std::sin(u),
                             r_ * std::cos(v)) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 2 * M_PI; }
  double vMin() const override { return 0; }
  double vMax() const override { return 2 * M_PI; }
  double uPeriod() const override { return 2 * M_PI; }
  double vPeriod() const override { return 2 * M_PI; }

private:
  double R_, r_;
};

/// Cone with its apex at the origin and half-angle a: u the angle, v the slant distance.
class Cone : public ParametricSurface
{
public:
  explicit Cone(double halfAngle)
    : s_(std::sin(halfAngle))
    , c_(std::cos(halfAngle))
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    return { v * s_ * std::cos(u), v * s_ * std::sin(u), v * c_ };
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    return { Eigen::Vector3d(-v * s_ * std::sin(u), v * s_ * std::cos(u), 0),
             Eigen::Vector3d(s_ * std::cos(u), s_ * std::sin(u), c_) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 2 * M_PI; }
  double vMin() const override { return 0; }
  double vMax() const override { return 100; }
  double uPeriod() const override { return 2 * M_PI; }

private:
  double s_, c_;
};

/// A curved patch over a strongly non-uniform parametrization: x = u^3 (a 16:1 stretch over
/// u in [0.25, 1]), y = v, and a cubic bump z = 2 x (1 - x) y (1 - y) (x + y), so that meshing
/// in plain uv would give badly shaped 3D triangles.
class WarpedPatch : public ParametricSurface
{
public:
  Eigen::Vector3d point(double u, double v) const override
  {
    const double x = u * u * u;
    return { x, v, bump(x, v) };
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    const double x = u * u * u, dx = 3 * u * u;
    const double bx = 2 * v * (1 - v) * ((1 - 2 * x) * (x + v) + x * (1 - x));
    const double by = 2 * x * (1 - x) * ((1 - 2 * v) * (x + v) + v * (1 - v));
    return { Eigen::Vector3d(dx, 0, bx * dx), Eigen::Vector3d(0, 1, by) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 1.5; }
  double vMin() const override { return -0.5; }
  double vMax() const override { return 1.5; }

private:
  static double bump(double x, double y) { return 2 * x * (1 - x) * y * (1 - y) * (x + y); }
};

/// Wraps a surface with a tighter parameter rectangle and counts evaluations outside it (in the
/// non-periodic directions): OCCT surfaces may fail far outside their range.
class DomainCheckingSurface : public ParametricSurface
{
public:
  DomainCheckingSurface(const ParametricSurface& surface,
                        double u0,
                        double u1,
                        double v0,
                        double v1)
    : surface_(surface)
    , u0_(u0)
    , u1_(u1)
    , v0_(v0)
    , v1_(v1)
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    check(u, v);
    return surface_.point(u, v);
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    check(u, v);
    return surface_.derivatives(u, v);
  }
  double uMin() const override { return u0_; }
  double uMax() const override { return u1_; }
  double vMin() const override { return v0_; }
  double vMax() const override { return v1_; }
  double uPeriod() const override { return surface_.uPeriod(); }
  double vPeriod() const override { return surface_.vPeriod(); }
  int outside() const { return outside_; }

private:
  void check(double u, double v) const
  {
    const bool uBad = uPeriod() == 0 && (u < u0_ || u > u1_);
    const bool vBad = vPeriod() == 0 && (v < v0_ || v > v1_);
    outside_ += (uBad || vBad) ? 1 : 0;
  }
  const ParametricSurface& surface_;
  double u0_, u1_, v0_, v1_;
  mutable int outside_ = 0;
};

} // namespace afm::test
