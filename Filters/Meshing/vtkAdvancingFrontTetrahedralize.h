/**
 * @class vtkAdvancingFrontTetrahedralize
 * @brief Fills closed triangle surfaces with tetrahedra by the edge-based advancing front method
 * of Kim, Kwon, Chae and Shim (2002).
 *
 * Input: a vtkPolyData or vtkUnstructuredGrid of linear or quadratic triangles forming one or
 * more closed shells (points with identical coordinates are merged). A cell array "SolidId"
 * groups shells into solids, each meshed on its own; a shell inside another is a cavity.
 *
 * Output port 0: vtkUnstructuredGrid of VTK_TETRA, or VTK_QUADRATIC_TETRA whose boundary
 * mid-nodes are the input's (Order). Every input triangle is a face of exactly one tet; input
 * points keep their coordinates (point array InputPointId). Cell arrays NormalizedRadiusRatio
 * (S = 3r/R), MinDihedralAngle, MaxDihedralAngle (degrees), Volume, Operator (names in the field
 * array OperatorNames; tets made by an optimization swap have the last name, "Swap"), Optimized
 * (1 where optimization moved a node of the tet or made it), SolidId and ScaledJacobian (of the
 * curved element for 10-node cells). Field data summarises the quality. When meshing cannot finish,
 * the remaining front is output as triangles (Operator -1) beside the tetrahedra made so far, and
 * an error says where.
 *
 * Cell array BoundaryFaceId (4 components) gives, for each local face of a tet in VTK's order
 * (0,1,3), (1,2,3), (2,0,3), (0,2,1), the input's FaceId of the boundary triangle it is, or -1.
 *
 * Output port 1: vtkTable histogram of NormalizedRadiusRatio in ten bins of 0.1 (on rank 0).
 *
 * Output port 2 (Boundary): the boundary triangles of the mesh as faces of its tets, 6-node for
 * 10-node output, on the points of port 0: cell arrays FaceId (the input's, 0 without one),
 * SolidId, ElementId (the tet's cell index in port 0) and ElementFace (its local face, 0-3 in
 * VTK's order). A face two solids share appears once for each.
 *
 * Solids are meshed in parallel on NumberOfThreads threads, and the spare threads mesh a big
 * solid's front in boxes at once (afm::advanceInBoxes). Under MPI, when only rank 0 holds
 * the surface (as the B-Rep Surface Mesh produces it), its solids are spread over the ranks;
 * the field-data summary on every rank describes the whole mesh.
 */
#ifndef vtkAdvancingFrontTetrahedralize_h
#define vtkAdvancingFrontTetrahedralize_h

#include "afmFiltersMeshingModule.h"

#include "vtkUnstructuredGridAlgorithm.h"

class AFMFILTERSMESHING_EXPORT vtkAdvancingFrontTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkAdvancingFrontTetrahedralize* New();
  vtkTypeMacro(vtkAdvancingFrontTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Orders
  {
    ORDER_FROM_INPUT = 0,
    ORDER_LINEAR = 1,
    ORDER_QUADRATIC = 2
  };

  /// 0: follow the input (quadratic triangles give 10-node tets), 1: linear, 2: quadratic.
  vtkSetClampMacro(Order, int, ORDER_FROM_INPUT, ORDER_QUADRATIC);
  vtkGetMacro(Order, int);

  /// Largest interior element size; 0 (default) takes sizes from the surface only.
  vtkSetClampMacro(ElementSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElementSize, double);

  /// Largest ratio of neighbouring element sizes going into the interior.
  vtkSetClampMacro(GrowthRate, double, 1.0, 10.0);
  vtkGetMacro(GrowthRate, double);

  /// Improve the mesh after the advancing front: quality smoothing of interior nodes and 2-3 /
  /// 3-2 swaps (surface nodes and faces never change). On by default.
  vtkSetMacro(Optimize, bool);
  vtkGetMacro(Optimize, bool);
  vtkBooleanMacro(Optimize, bool);

  /// Number of optimization passes (smoothing sweep, then swap sweeps).
  vtkSetClampMacro(OptimizationPasses, int, 1, 100);
  vtkGetMacro(OptimizationPasses, int);

  /// Worker threads; solids are meshed in parallel, and the spare ones mesh a big solid's front
  /// in boxes and run its optimizer (the result does not depend on this). 0 (default): one per
  /// core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

  /// Free memory (MB) below which meshing stops with an error rather than risk the kernel's
  /// OOM killer. -1 (default): the environment variable AFM_MEMORY_RESERVE_MB, else 3% of the
  /// machine's memory and at least 256 MB; 0: no guard.
  vtkSetClampMacro(MemoryReserve, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MemoryReserve, double);

  /// Optional input port 1, SizeField: any dataset whose point array SizeArray (default "Size")
  /// gives the wanted element size at its points, interpolated inside its cells; the interior
  /// size is the smallest of it and the sizes graded from the surface, graded by GrowthRate.
  void SetSizeFieldConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  vtkSetStringMacro(SizeArray);
  vtkGetStringMacro(SizeArray);

protected:
  vtkAdvancingFrontTetrahedralize();
  ~vtkAdvancingFrontTetrahedralize() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkAdvancingFrontTetrahedralize(const vtkAdvancingFrontTetrahedralize&) = delete;
  void operator=(const vtkAdvancingFrontTetrahedralize&) = delete;

  int Order = ORDER_FROM_INPUT;
  double ElementSize = 0.0;
  double GrowthRate; // afm::defaultVolumeGrowthRate
  bool Optimize = true;
  int OptimizationPasses; // afm::defaultOptimizationPasses
  int NumberOfThreads = 0;
  double MemoryReserve = -1.0;
  char* SizeArray = nullptr;
};

#endif
