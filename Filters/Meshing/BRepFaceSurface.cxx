#include "BRepFaceSurface.h"

#include <BRepTools.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

namespace afm
{
namespace
{
Eigen::Vector3d toEigen(const gp_XYZ& p)
{
  return { p.X(), p.Y(), p.Z() };
}
}

BRepFaceSurface::BRepFaceSurface(const TopoDS_Face& face)
  : Surface(face, Standard_True)
{
  BRepTools::UVBounds(face, UMin, UMax, VMin, VMax);
}

Eigen::Vector3d BRepFaceSurface::point(double u, double v) const
{
  return toEigen(Surface.Value(u, v).XYZ());
}

SurfaceDerivatives BRepFaceSurface::derivatives(double u, double v) const
{
  gp_Pnt p;
  gp_Vec du, dv;
  Surface.D1(u, v, p, du, dv);
  return { toEigen(du.XYZ()), toEigen(dv.XYZ()) };
}

SurfaceSecondDerivatives BRepFaceSurface::secondDerivatives(double u, double v) const
{
  gp_Pnt p;
  gp_Vec du, dv, duu, dvv, duv;
  Surface.D2(u, v, p, du, dv, duu, dvv, duv);
  return { toEigen(duu.XYZ()), toEigen(duv.XYZ()), toEigen(dvv.XYZ()) };
}

double BRepFaceSurface::uPeriod() const
{
  return Surface.IsUPeriodic() ? Surface.UPeriod() : 0.0;
}

double BRepFaceSurface::vPeriod() const
{
  return Surface.IsVPeriodic() ? Surface.VPeriod() : 0.0;
}
}
