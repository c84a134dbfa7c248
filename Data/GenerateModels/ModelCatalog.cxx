#include "ModelCatalog.h"

#include "PaperModels.h"
#include "SimpleModels.h"

namespace afm::data
{
const std::vector<ModelDefinition>& ModelCatalog()
{
  static const std::vector<ModelDefinition> catalog = {
    { "cube", "Cube, side 10", MakeCube },
    { "cylinder", "Cylinder, radius 5, height 10, axis z", MakeCylinder },
    { "sphere", "Sphere, radius 5, centred at the origin", MakeSphere },
    { "torus", "Torus, major radius 10, minor radius 3, axis z", MakeTorus },
    { "box_with_hole", "Block 20 x 20 x 10 with a radius 4 through hole along z", MakeBoxWithHole },
    { "two_boxes", "Two 10 mm cubes side by side sharing one face (two solids)", MakeTwoBoxes },
    { "cantilever_beam",
      "Bar 200 x 10 x 10 along x (solver test: cantilever)",
      MakeCantileverBeam },
    { "quarter_tube",
      "Quarter of a tube, radii 10 and 20, length 10 along z (solver test: Lame)",
      MakeQuarterTube },
    { "cylinder_with_holes",
      "Flanged hub, counterbored bore, 8 bolt holes, 4 radial cross holes (paper Fig. 13)",
      MakeCylinderWithHoles },
    { "connecting_rod",
      "Connecting rod: bosses with chamfered bores, I-section shank, fillets, oil holes (Fig. 14)",
      MakeConnectingRod },
    { "object_with_holes",
      "Block 60 x 40 x 20 with 5 through holes along x, y and z (Fig. 15)",
      MakeObjectWithHoles },
    { "forging_die",
      "Die block 100 x 70 x 30, shallow drafted and filleted cavity, 2 dowel holes (Fig. 16)",
      MakeForgingDie },
  };
  return catalog;
}
} // namespace afm::data
