#include "MeshState.h"

#include "Quality.h"

namespace afm
{

std::array<Face, 4> outwardFaces(const Tet& t)
{
  return { Face{ t[1], t[2], t[3] },
           Face{ t[0], t[3], t[2] },
           Face{ t[0], t[1], t[3] },
           Face{ t[0], t[2], t[1] } };
}

MeshState::MeshState(std::vector<Eigen::Vector3d> initialPoints)
  : points(std::move(initialPoints))
  , front(points)
{
}

int MeshState::addPoint(const Eigen::Vector3d& p)
{
  points.push_back(p);
  return static_cast<int>(points.size()) - 1;
}

int MeshState::consumedFaceCount(const Tet& t) const
{
  int count = 0;
  for (const Face& f : outwardFaces(t))
    count += front.findFace(f[0], f[1], f[2]) >= 0;
  return count;
}

int MeshState::addTet(const Tet& t, Operator op)
{
  for (const Face& f : outwardFaces(t))
  {
    const int existing = front.findFace(f[0], f[1], f[2]);
    if (existing >= 0)
      front.removeFace(existing);
    else
      front.addFace({ f[0], f[2], f[1] });
  }
  return recordTet(t, op);
}

int MeshState::recordTet(const Tet& t, Operator op)
{
  tets.push_back(t);
  tetOperator.push_back(op);
  tetAlive.push_back(true);
  MeshedVolume += tetVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  ++LiveTets;
  return static_cast<int>(tets.size()) - 1;
}

void MeshState::removeTet(int tetId)
{
  if (!tetAlive[tetId])
    return;
  const Tet& t = tets[tetId];
  for (const Face& f : outwardFaces(t))
  {
    const int inward = front.findFace(f[0], f[2], f[1]);
    if (inward >= 0)
      front.removeFace(inward);
    else
      front.addFace(f);
  }
  tetAlive[tetId] = false;
  MeshedVolume -= tetVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  --LiveTets;
}

void MeshState::popLastTet()
{
  removeTet(static_cast<int>(tets.size()) - 1);
  tets.pop_back();
  tetOperator.pop_back();
  tetAlive.pop_back();
}

} // namespace afm
