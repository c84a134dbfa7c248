// A B-Rep face's surface (OCCT BRepAdaptor_Surface, with the face's location) seen by the
// meshing core as an afm::ParametricSurface.
#ifndef afm_BRepFaceSurface_h
#define afm_BRepFaceSurface_h

#include "ParametricSurface.h"

#include <BRepAdaptor_Surface.hxx>
#include <TopoDS_Face.hxx>

namespace afm
{
class BRepFaceSurface : public ParametricSurface
{
public:
  explicit BRepFaceSurface(const TopoDS_Face& face);

  Eigen::Vector3d point(double u, double v) const override;
  SurfaceDerivatives derivatives(double u, double v) const override;
  SurfaceSecondDerivatives secondDerivatives(double u, double v) const override;
  double uMin() const override { return UMin; }
  double uMax() const override { return UMax; }
  double vMin() const override { return VMin; }
  double vMax() const override { return VMax; }
  double uPeriod() const override;
  double vPeriod() const override;

private:
  BRepAdaptor_Surface Surface;
  double UMin, UMax, VMin, VMax; // the face's uv bounds (trimmed), not the surface's
};
}

#endif
