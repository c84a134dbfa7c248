// vtkCalculiXInpWriter and vtkGmshMeshWriter on small hand-made grids: two tets sharing a face,
// 4- and 10-node, one or two solids, with and without SolidId / BoundaryFaceId; meshes that
// must be refused (an unfinished front's triangles, other cells, empty) and unwritable paths;
// Gmsh reading its file back with the same physical groups (skipped without gmsh).
#include "vtkCalculiXInpWriter.h"
#include "vtkGmshMeshWriter.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
struct GridOptions
{
  bool quadratic = false;
  bool twoSolids = true;
  bool solidIds = true;
  bool boundaryIds = true;
};

const double Corners[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } };
// Tet A = (0,1,2,3) and tet B = (1,2,3,4), both positive, sharing the face {1,2,3}: A's local
// face 1 and B's local face 3.
const vtkIdType TetCorners[2][4] = { { 0, 1, 2, 3 }, { 1, 2, 3, 4 } };
const int EdgeCorners[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };

vtkSmartPointer<vtkUnstructuredGrid> twoTets(const GridOptions& o)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : Corners)
  {
    points->InsertNextPoint(p);
  }
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> mids;
  grid->SetPoints(points);
  for (const auto& corners : TetCorners)
  {
    std::vector<vtkIdType> ids(corners, corners + 4);
    if (o.quadratic)
    {
      for (const auto& e : EdgeCorners)
      {
        const vtkIdType a = std::min(corners[e[0]], corners[e[1]]);
        const vtkIdType b = std::max(corners[e[0]], corners[e[1]]);
        auto it = mids.find({ a, b });
        if (it == mids.end())
        {
          double pa[3], pb[3];
          points->GetPoint(a, pa);
          points->GetPoint(b, pb);
          it = mids
                 .emplace(std::make_pair(a, b),
                          points->InsertNextPoint(
                            (pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2))
                 .first;
        }
        ids.push_back(it->second);
      }
    }
    grid->InsertNextCell(o.quadratic ? VTK_QUADRATIC_TETRA : VTK_TETRA,
                         static_cast<vtkIdType>(ids.size()),
                         ids.data());
  }
  if (o.solidIds)
  {
    vtkNew<vtkIntArray> solid;
    solid->SetName("SolidId");
    solid->InsertNextValue(0);
    solid->InsertNextValue(o.twoSolids ? 1 : 0);
    grid->GetCellData()->AddArray(solid);
  }
  if (o.boundaryIds)
  {
    vtkNew<vtkIntArray> faces;
    faces->SetName("BoundaryFaceId");
    faces->SetNumberOfComponents(4);
    const int shared = o.twoSolids ? 12 : -1;
    const int a[4] = { 10, shared, 11, 13 };
    const int b[4] = { 20, 20, 20, shared };
    faces->InsertNextTypedTuple(a);
    faces->InsertNextTypedTuple(b);
    grid->GetCellData()->AddArray(faces);
  }
  vtkNew<vtkIntArray> op;
  op->SetName("Operator");
  op->InsertNextValue(0);
  op->InsertNextValue(1);
  grid->GetCellData()->AddArray(op);
  return grid;
}

std::string tempPath(const std::string& name)
{
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/afm_solverformats_" +
         std::to_string(::getpid()) + "_" + name;
}

bool exists(const std::string& path)
{
  return std::ifstream(path).good();
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    out.push_back(line);
  }
  return out;
}

// The data lines of an .inp keyword block whose keyword line starts with `header`.
std::vector<std::string> inpBlock(const std::string& text, const std::string& header)
{
  std::vector<std::string> all = lines(text), block;
  for (size_t i = 0; i < all.size(); ++i)
  {
    if (all[i] == header)
    {
      for (size_t j = i + 1; j < all.size() && all[j][0] != '*'; ++j)
      {
        block.push_back(all[j]);
      }
      return block;
    }
  }
  ADD_FAILURE() << "no line '" << header << "' in\n" << text;
  return block;
}

std::vector<long> numbers(const std::string& line)
{
  std::vector<long> out;
  std::string s = line;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  long v;
  while (in >> v)
  {
    out.push_back(v);
  }
  return out;
}

std::set<long> setIds(const std::vector<std::string>& block)
{
  std::set<long> ids;
  for (const std::string& l : block)
  {
    for (long v : numbers(l))
    {
      ids.insert(v);
    }
  }
  return ids;
}

// Errors reported by a writer.
struct ErrorCatcher : public vtkCommand
{
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages.push_back(static_cast<const char*>(data));
  }
  std::vector<std::string> Messages;
};

template<typename Writer>
std::string writeExpectingError(vtkUnstructuredGrid* grid, const std::string& path)
{
  vtkNew<Writer> writer;
  vtkNew<ErrorCatcher> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(errors->Messages.size(), 1u);
  EXPECT_FALSE(exists(path)) << path;
  EXPECT_FALSE(exists(path + ".partial-" + std::to_string(::getpid()))) << path;
  return errors->Messages.empty() ? std::string() : errors->Messages.front();
}

template<typename Writer>
std::string writeOk(vtkUnstructuredGrid* grid, const std::string& name)
{
  const std::string path = tempPath(name);
  vtkNew<Writer> writer;
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  const std::string text = readFile(path);
  std::remove(path.c_str());
  return text;
}

// ---- CalculiX ----------------------------------------------------------------------------

TEST(CalculiXInp, LinearTwoSolids)
{
  const std::string text = writeOk<vtkCalculiXInpWriter>(twoTets({}), "linear.inp");
  for (std::string line : lines(text)) // model data only: no step, no material
  {
    std::transform(line.begin(), line.end(), line.begin(), ::toupper);
    EXPECT_NE(line.rfind("*STEP", 0), 0u) << line;
    EXPECT_NE(line.rfind("*MATERIAL", 0), 0u) << line;
  }
  const auto nodes = inpBlock(text, "*NODE, NSET=NALL");
  ASSERT_EQ(nodes.size(), 5u);
  EXPECT_EQ(nodes[0], "1, 0, 0, 0");
  EXPECT_EQ(nodes[4], "5, 1, 1, 1");
  const auto solid0 = inpBlock(text, "*ELEMENT, TYPE=C3D4, ELSET=SOLID_0");
  const auto solid1 = inpBlock(text, "*ELEMENT, TYPE=C3D4, ELSET=SOLID_1");
  ASSERT_EQ(solid0.size(), 1u);
  ASSERT_EQ(solid1.size(), 1u);
  EXPECT_EQ(numbers(solid0[0]), (std::vector<long>{ 1, 1, 2, 3, 4 }));
  EXPECT_EQ(numbers(solid1[0]), (std::vector<long>{ 2, 2, 3, 4, 5 }));
  EXPECT_EQ(inpBlock(text, "*ELSET, ELSET=EALL, GENERATE"),
            (std::vector<std::string>{ "1, 2, 1" }));
  // VTK face f -> S2, S3, S4, S1. The shared face is A's face 1 (S3) and B's face 3 (S1).
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_12, TYPE=ELEMENT"),
            (std::vector<std::string>{ "1, S3", "2, S1" }));
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_10, TYPE=ELEMENT"),
            (std::vector<std::string>{ "1, S2" }));
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_11, TYPE=ELEMENT"),
            (std::vector<std::string>{ "1, S4" }));
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_13, TYPE=ELEMENT"),
            (std::vector<std::string>{ "1, S1" }));
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_20, TYPE=ELEMENT"),
            (std::vector<std::string>{ "2, S2", "2, S3", "2, S4" }));
  EXPECT_EQ(setIds(inpBlock(text, "*NSET, NSET=FACE_12")), (std::set<long>{ 2, 3, 4 }));
  EXPECT_EQ(setIds(inpBlock(text, "*NSET, NSET=FACE_10")), (std::set<long>{ 1, 2, 4 }));
  EXPECT_EQ(setIds(inpBlock(text, "*NSET, NSET=FACE_20")), (std::set<long>{ 2, 3, 4, 5 }));
}

// CalculiX's ifacet table (1-based corners of S1..S4) against what the writer's mapping gives
// for every VTK face of tet A: the same corner sets.
TEST(CalculiXInp, FaceNumberingMatchesCalculiX)
{
  const std::set<long> ccxFaces[4] = { { 1, 3, 2 }, { 1, 2, 4 }, { 2, 3, 4 }, { 1, 4, 3 } };
  const std::string text = writeOk<vtkCalculiXInpWriter>(twoTets({}), "faces.inp");
  const std::map<std::string, std::set<long>> vtkFaceOfA = { { "S_FACE_10", { 1, 2, 4 } },
                                                             { "S_FACE_12", { 2, 3, 4 } },
                                                             { "S_FACE_11", { 3, 1, 4 } },
                                                             { "S_FACE_13", { 1, 3, 2 } } };
  for (const auto& f : vtkFaceOfA)
  {
    const auto block = inpBlock(text, "*SURFACE, NAME=" + f.first + ", TYPE=ELEMENT");
    ASSERT_FALSE(block.empty());
    const std::string& line = block.front(); // element 1 = tet A = nodes 1 2 3 4
    ASSERT_EQ(line.substr(0, 4), "1, S");
    const int s = std::stoi(line.substr(4));
    ASSERT_GE(s, 1);
    ASSERT_LE(s, 4);
    EXPECT_EQ(ccxFaces[s - 1], f.second) << f.first;
  }
}

TEST(CalculiXInp, QuadraticNodeOrderAndFaceSets)
{
  GridOptions o;
  o.quadratic = true;
  auto grid = twoTets(o);
  const std::string text = writeOk<vtkCalculiXInpWriter>(grid, "quadratic.inp");
  const auto solid0 = inpBlock(text, "*ELEMENT, TYPE=C3D10, ELSET=SOLID_0");
  ASSERT_EQ(solid0.size(), 1u);
  std::vector<long> expected = { 1 };
  vtkIdType npts;
  const vtkIdType* pts;
  grid->GetCellPoints(0, npts, pts);
  for (vtkIdType k = 0; k < npts; ++k)
  {
    expected.push_back(pts[k] + 1); // C3D10's order is VTK's
  }
  EXPECT_EQ(numbers(solid0[0]), expected);
  EXPECT_EQ(inpBlock(text, "*NODE, NSET=NALL").size(), 5u + 9u); // 9 distinct edges
  // The shared face {1,2,3} (0-based) with its three mid-nodes.
  const std::set<long> shared = setIds(inpBlock(text, "*NSET, NSET=FACE_12"));
  EXPECT_EQ(shared.size(), 6u);
  std::set<long> expectedShared = { 2, 3, 4 };
  for (int e : { 5, 8, 9 }) // A's mid-nodes on edges (1,2), (1,3), (2,3)
  {
    expectedShared.insert(pts[e] + 1);
  }
  EXPECT_EQ(shared, expectedShared);
  EXPECT_EQ(setIds(inpBlock(text, "*NSET, NSET=FACE_20")).size(), 4u + 6u);
}

TEST(CalculiXInp, MissingArraysGiveSolidZeroAndFaceZero)
{
  GridOptions o;
  o.solidIds = false;
  o.boundaryIds = false;
  const std::string text = writeOk<vtkCalculiXInpWriter>(twoTets(o), "noarrays.inp");
  EXPECT_EQ(inpBlock(text, "*ELEMENT, TYPE=C3D4, ELSET=SOLID_0").size(), 2u);
  EXPECT_EQ(text.find("SOLID_1"), std::string::npos);
  // The boundary: every face but the shared one, all face 0.
  EXPECT_EQ(inpBlock(text, "*SURFACE, NAME=S_FACE_0, TYPE=ELEMENT"),
            (std::vector<std::string>{ "1, S2", "1, S4", "1, S1", "2, S2", "2, S3", "2, S4" }));
  EXPECT_EQ(setIds(inpBlock(text, "*NSET, NSET=FACE_0")), (std::set<long>{ 1, 2, 3, 4, 5 }));
  EXPECT_NE(text.find("no BoundaryFaceId"), std::string::npos);
}

TEST(CalculiXInp, CoordinatesFitCalculiXFields)
{
  auto grid = twoTets({});
  grid->GetPoints()->SetPoint(0, -1.0 / 3.0 * 1e-7, 2.0 / 3.0, -123456.789012345678);
  const std::string text = writeOk<vtkCalculiXInpWriter>(grid, "precision.inp");
  const std::string node = inpBlock(text, "*NODE, NSET=NALL").front();
  std::istringstream fields(node);
  std::string field;
  std::vector<double> values;
  while (std::getline(fields, field, ','))
  {
    EXPECT_LE(field.size(), 21u) << node; // ", " + at most 20 characters
    values.push_back(std::stod(field));
  }
  ASSERT_EQ(values.size(), 4u);
  EXPECT_NEAR(values[1], -1.0 / 3.0 * 1e-7, 1e-20);
  EXPECT_EQ(values[2], 2.0 / 3.0); // the shortest exact form fits
  EXPECT_NEAR(values[3], -123456.789012345678, 1e-9);
}

// ---- Gmsh --------------------------------------------------------------------------------

struct Msh
{
  std::vector<std::string> physicalNames;
  std::map<int, std::vector<std::vector<long>>> elementsByType; // type -> [tag, nodes...]
  std::map<std::pair<int, int>, int> elementBlocks;             // (dim, entity) -> type
  std::map<long, std::array<double, 3>> nodes;
  std::string entities;
};

Msh parseMsh(const std::string& text)
{
  Msh m;
  const std::vector<std::string> all = lines(text);
  auto section = [&](const std::string& name) -> size_t
  {
    for (size_t i = 0; i < all.size(); ++i)
    {
      if (all[i] == name)
      {
        return i + 1;
      }
    }
    ADD_FAILURE() << "no " << name;
    return all.size();
  };
  size_t i = section("$MeshFormat");
  EXPECT_EQ(all.at(i), "4.1 0 8");
  i = section("$PhysicalNames");
  const int names = std::stoi(all.at(i));
  for (int k = 1; k <= names; ++k)
  {
    m.physicalNames.push_back(all.at(i + k));
  }
  i = section("$Entities");
  for (; i < all.size() && all[i] != "$EndEntities"; ++i)
  {
    m.entities += all[i] + "\n";
  }
  i = section("$Nodes");
  std::vector<long> head = numbers(all.at(i++));
  for (long b = 0; b < head.at(0); ++b)
  {
    const std::vector<long> block = numbers(all.at(i++));
    const long n = block.at(3);
    std::vector<long> tags;
    for (long k = 0; k < n; ++k)
    {
      tags.push_back(std::stol(all.at(i++)));
    }
    for (long k = 0; k < n; ++k)
    {
      std::istringstream in(all.at(i++));
      std::array<double, 3> x;
      in >> x[0] >> x[1] >> x[2];
      m.nodes[tags[static_cast<size_t>(k)]] = x;
    }
  }
  EXPECT_EQ(static_cast<long>(m.nodes.size()), head.at(1));
  i = section("$Elements");
  head = numbers(all.at(i++));
  long count = 0;
  for (long b = 0; b < head.at(0); ++b)
  {
    const std::vector<long> block = numbers(all.at(i++));
    m.elementBlocks[{ static_cast<int>(block.at(0)), static_cast<int>(block.at(1)) }] =
      static_cast<int>(block.at(2));
    for (long k = 0; k < block.at(3); ++k, ++count)
    {
      m.elementsByType[static_cast<int>(block.at(2))].push_back(numbers(all.at(i++)));
    }
  }
  EXPECT_EQ(count, head.at(1));
  return m;
}

TEST(GmshMsh, LinearTwoSolids)
{
  const Msh m = parseMsh(writeOk<vtkGmshMeshWriter>(twoTets({}), "linear.msh"));
  EXPECT_EQ(m.physicalNames,
            (std::vector<std::string>{ "3 1 \"SOLID_0\"",
                                       "3 2 \"SOLID_1\"",
                                       "2 11 \"FACE_10\"",
                                       "2 12 \"FACE_11\"",
                                       "2 13 \"FACE_12\"",
                                       "2 14 \"FACE_13\"",
                                       "2 21 \"FACE_20\"" }));
  ASSERT_EQ(m.elementsByType.count(4), 1u);
  EXPECT_EQ(m.elementsByType.at(4).size(), 2u);
  EXPECT_EQ(m.elementsByType.at(4)[0], (std::vector<long>{ 1, 1, 2, 3, 4 }));
  EXPECT_EQ(m.elementsByType.at(4)[1], (std::vector<long>{ 2, 2, 3, 4, 5 }));
  // 3 + 3 outer faces, the shared one once: 7 triangles; A's shared face, outward from solid 0.
  EXPECT_EQ(m.elementsByType.at(2).size(), 7u);
  EXPECT_EQ(m.elementBlocks.at({ 2, 13 }), 2);
  EXPECT_EQ(m.elementBlocks.at({ 3, 2 }), 4);
  bool foundShared = false;
  for (const auto& t : m.elementsByType.at(2))
  {
    if (std::set<long>(t.begin() + 1, t.end()) == std::set<long>{ 2, 3, 4 })
    {
      EXPECT_EQ(std::vector<long>(t.begin() + 1, t.end()), (std::vector<long>{ 2, 3, 4 }));
      foundShared = true;
    }
  }
  EXPECT_TRUE(foundShared);
  // Volume 2 is bounded by the shared surface (13) seen from its back: -13.
  EXPECT_NE(m.entities.find(" 1 2 2 -13 21\n"), std::string::npos) << m.entities;
  EXPECT_EQ(m.nodes.size(), 5u);
  EXPECT_EQ(m.nodes.at(5), (std::array<double, 3>{ 1, 1, 1 }));
}

TEST(GmshMsh, QuadraticNodeOrderSwapsTheLastTwoMidNodes)
{
  GridOptions o;
  o.quadratic = true;
  auto grid = twoTets(o);
  const Msh m = parseMsh(writeOk<vtkGmshMeshWriter>(grid, "quadratic.msh"));
  ASSERT_EQ(m.elementsByType.at(11).size(), 2u);
  ASSERT_EQ(m.elementsByType.at(9).size(), 7u);
  for (const auto& e : m.elementsByType.at(11))
  {
    // Gmsh's 10-node tet: mid-nodes on edges 01 12 20 30 32 31.
    const int gmshEdges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 3, 0 }, { 3, 2 }, { 3, 1 } };
    for (int k = 0; k < 6; ++k)
    {
      const auto& a = m.nodes.at(e[1 + gmshEdges[k][0]]);
      const auto& b = m.nodes.at(e[1 + gmshEdges[k][1]]);
      const auto& mid = m.nodes.at(e[5 + k]);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_DOUBLE_EQ(mid[c], (a[c] + b[c]) / 2) << "element " << e[0] << " node " << 4 + k;
      }
    }
  }
  for (const auto& t : m.elementsByType.at(9))
  {
    const int edges[3][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 } };
    for (int k = 0; k < 3; ++k)
    {
      const auto& a = m.nodes.at(t[1 + edges[k][0]]);
      const auto& b = m.nodes.at(t[1 + edges[k][1]]);
      const auto& mid = m.nodes.at(t[4 + k]);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_DOUBLE_EQ(mid[c], (a[c] + b[c]) / 2);
      }
    }
  }
}

TEST(GmshMsh, MissingArraysGiveSolidZeroAndFaceZero)
{
  GridOptions o;
  o.solidIds = false;
  o.boundaryIds = false;
  const Msh m = parseMsh(writeOk<vtkGmshMeshWriter>(twoTets(o), "noarrays.msh"));
  EXPECT_EQ(m.physicalNames, (std::vector<std::string>{ "3 1 \"SOLID_0\"", "2 1 \"FACE_0\"" }));
  EXPECT_EQ(m.elementsByType.at(4).size(), 2u);
  EXPECT_EQ(m.elementsByType.at(2).size(), 6u);
}

// Gmsh itself reads the file and saves it again: same physical groups, same element counts.
TEST(GmshMsh, GmshReadsItBack)
{
  const char* gmsh = "/usr/bin/gmsh";
  if (access(gmsh, X_OK) != 0)
  {
    GTEST_SKIP() << "gmsh is not installed (Debian package gmsh)";
  }
  for (bool quadratic : { false, true })
  {
    GridOptions o;
    o.quadratic = quadratic;
    const std::string in = tempPath(quadratic ? "in2.msh" : "in1.msh");
    const std::string out = tempPath(quadratic ? "out2.msh" : "out1.msh");
    vtkNew<vtkGmshMeshWriter> writer;
    writer->SetInputData(twoTets(o));
    writer->SetFileName(in.c_str());
    ASSERT_EQ(writer->Write(), 1);
    const std::string command =
      std::string(gmsh) + " " + in + " -save -format msh41 -o " + out + " > " + out + ".log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << readFile(out + ".log");
    const std::string log = readFile(out + ".log");
    EXPECT_EQ(log.find("Error"), std::string::npos) << log;
    const Msh written = parseMsh(readFile(in));
    const Msh reread = parseMsh(readFile(out));
    std::vector<std::string> a = written.physicalNames, b = reread.physicalNames;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
    for (int type : { 2, 4, 9, 11 })
    {
      const size_t na =
        written.elementsByType.count(type) ? written.elementsByType.at(type).size() : 0;
      const size_t nb =
        reread.elementsByType.count(type) ? reread.elementsByType.at(type).size() : 0;
      EXPECT_EQ(na, nb) << "element type " << type;
    }
    // Gmsh's own check of the elements in its node order: every Jacobian positive.
    const std::string geo = tempPath(quadratic ? "quality2.geo" : "quality1.geo");
    std::ofstream(geo) << "Merge \"" << in << "\";\n"
                       << "Plugin(AnalyseMeshQuality).JacobianDeterminant = 1;\n"
                       << "Plugin(AnalyseMeshQuality).CreateView = 0;\n"
                       << "Plugin(AnalyseMeshQuality).DimensionOfElements = 3;\n"
                       << "Plugin(AnalyseMeshQuality).Run;\n";
    // -0 also writes <geo>_unrolled.
    const std::string quality = std::string(gmsh) + " " + geo + " -0 > " + geo + ".log 2>&1";
    ASSERT_EQ(std::system(quality.c_str()), 0) << readFile(geo + ".log");
    const std::string qlog = readFile(geo + ".log");
    const size_t at = qlog.find("minJ      =");
    ASSERT_NE(at, std::string::npos) << qlog;
    EXPECT_GT(std::stod(qlog.substr(at + 11)), 0.0) << qlog.substr(at, 80);
    for (const std::string& f : { in, out, out + ".log", geo, geo + ".log", geo + "_unrolled" })
    {
      std::remove(f.c_str());
    }
  }
}

// ---- refusals, both writers --------------------------------------------------------------

template<typename Writer>
void checkRefusals(const std::string& ext)
{
  // An unfinished front: triangles with Operator -1 beside the tets.
  {
    auto grid = twoTets({});
    const vtkIdType tri[3] = { 0, 1, 4 };
    grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
    for (const char* name : { "SolidId", "Operator" })
    {
      vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray(name))
        ->InsertNextValue(std::string(name) == "Operator" ? -1 : 0);
    }
    const int none[4] = { -1, -1, -1, -1 };
    vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("BoundaryFaceId"))
      ->InsertNextTypedTuple(none);
    const std::string message = writeExpectingError<Writer>(grid, tempPath("front" + ext));
    EXPECT_NE(message.find("incomplete"), std::string::npos) << message;
    EXPECT_NE(message.find("Operator -1"), std::string::npos) << message;
    EXPECT_NE(message.find(tempPath("front" + ext)), std::string::npos) << message;
  }
  // Any other cell type.
  {
    auto grid = twoTets({});
    const vtkIdType line[2] = { 0, 4 };
    grid->InsertNextCell(VTK_LINE, 2, line);
    grid->GetCellData()->Initialize();
    const std::string message = writeExpectingError<Writer>(grid, tempPath("line" + ext));
    EXPECT_NE(message.find("line"), std::string::npos) << message;
    EXPECT_NE(message.find("only 4-node or 10-node tetrahedra"), std::string::npos) << message;
  }
  // An empty mesh.
  {
    vtkNew<vtkUnstructuredGrid> grid;
    vtkNew<vtkPoints> points;
    grid->SetPoints(points);
    const std::string message = writeExpectingError<Writer>(grid, tempPath("empty" + ext));
    EXPECT_NE(message.find("empty"), std::string::npos) << message;
  }
  // A bad BoundaryFaceId.
  {
    auto grid = twoTets({});
    vtkNew<vtkIntArray> faces;
    faces->SetName("BoundaryFaceId");
    faces->InsertNextValue(1);
    faces->InsertNextValue(2);
    grid->GetCellData()->AddArray(faces);
    const std::string message = writeExpectingError<Writer>(grid, tempPath("faces" + ext));
    EXPECT_NE(message.find("BoundaryFaceId has 1 components"), std::string::npos) << message;
  }
  // A directory that does not exist, and one that cannot be written.
  {
    const std::string message =
      writeExpectingError<Writer>(twoTets({}), "/nonexistent-afm-dir/mesh" + ext);
    EXPECT_NE(message.find("/nonexistent-afm-dir/mesh" + ext), std::string::npos) << message;
  }
  // An existing file is left as it was when the mesh is refused.
  {
    const std::string path = tempPath("keep" + ext);
    std::ofstream(path) << "old";
    auto grid = twoTets({});
    const vtkIdType line[2] = { 0, 4 };
    grid->InsertNextCell(VTK_LINE, 2, line);
    grid->GetCellData()->Initialize();
    vtkNew<Writer> writer;
    vtkNew<ErrorCatcher> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(grid);
    writer->SetFileName(path.c_str());
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_EQ(readFile(path), "old");
    std::remove(path.c_str());
  }
}

TEST(CalculiXInp, Refusals)
{
  checkRefusals<vtkCalculiXInpWriter>(".inp");
}

TEST(GmshMsh, Refusals)
{
  checkRefusals<vtkGmshMeshWriter>(".msh");
}

TEST(SolverFormats, MixedOrdersAreRefused)
{
  GridOptions o;
  o.quadratic = true;
  auto grid = twoTets(o);
  const vtkIdType tet[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  grid->GetCellData()->Initialize();
  const std::string message = writeExpectingError<vtkGmshMeshWriter>(grid, tempPath("mixed.msh"));
  EXPECT_NE(message.find("mixes"), std::string::npos) << message;
}

TEST(SolverFormats, NoFileName)
{
  vtkNew<vtkCalculiXInpWriter> writer;
  vtkNew<ErrorCatcher> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(twoTets({}));
  EXPECT_EQ(writer->Write(), 0);
  ASSERT_EQ(errors->Messages.size(), 1u);
  EXPECT_NE(errors->Messages[0].find("FileName"), std::string::npos);
}
}
