/**
 * @class vtkBRepSurfaceMesh
 * @brief Size-controlled 3- or 6-node triangle mesh of every face of the exact B-Rep carried by
 * the IGES B-Rep Reader's output (field-data string array "BRep").
 *
 * Each B-Rep edge is discretized once (spacing from the size field along its arc length) and
 * shared by its faces; each face is meshed in its parameter plane with the surface metric. The
 * triangles of each solid form a closed, outward-oriented surface (checked; offending edges are
 * reported); a face shared by two solids is meshed once and output once per solid, oriented
 * outwards for each. Order 2 gives VTK_QUADRATIC_TRIANGLE cells whose mid-nodes lie on the
 * edge curves or on the surface.
 *
 * Output: vtkUnstructuredGrid with cell arrays FaceId, SolidId (-1 for faces of no solid),
 * NormalizedRadiusRatio (2r/R of the corner triangle) and MinAngle (degrees); field data: the
 * input's field data (BRep, counts, unit), FailedFaces, ElementSizeUsed.
 */
#ifndef vtkBRepSurfaceMesh_h
#define vtkBRepSurfaceMesh_h

#include "afmFiltersMeshingModule.h"

#include "vtkUnstructuredGridAlgorithm.h"

#include <utility>
#include <vector>

class AFMFILTERSMESHING_EXPORT vtkBRepSurfaceMesh : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBRepSurfaceMesh* New();
  vtkTypeMacro(vtkBRepSurfaceMesh, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// 1: 3-node triangles; 2 (default): 6-node triangles with mid-nodes on the geometry.
  vtkSetClampMacro(Order, int, 1, 2);
  vtkGetMacro(Order, int);

  /// Target (largest) edge length; 0 (default) chooses 1/20 of the bounding-box diagonal.
  vtkSetClampMacro(ElementSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElementSize, double);

  /// Smallest edge length curvature refinement may ask for; 0: ElementSize / 100, and 1/100
  /// of a solid's own diagonal in a solid smaller than that (a small part of a large model).
  vtkSetClampMacro(MinElementSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinElementSize, double);

  /// Elements per 2*pi radians of curvature (per full circle); 0 turns curvature sizing off.
  vtkSetClampMacro(CurvatureElements, double, 0.0, 1000.0);
  vtkGetMacro(CurvatureElements, double);

  /// Largest ratio of neighbouring element sizes.
  vtkSetClampMacro(GrowthRate, double, 1.01, 10.0);
  vtkGetMacro(GrowthRate, double);

  /// Proximity sizing: where a solid's wall is thinner than this many elements of the size the
  /// other settings give, elements there are made thickness / ElementsAcrossThickness long; where
  /// that is below MinElementSize nothing changes and a warning names the solid. Where a face's
  /// own boundary curves come closer across it than an element (a hole beside the face's edge or
  /// another hole), the elements there get the gap's width, down to MinElementSize. 0 = off
  /// (both); default 2.
  vtkSetClampMacro(ElementsAcrossThickness, int, 0, 20);
  vtkGetMacro(ElementsAcrossThickness, int);

  /// FaceSizes: the largest edge length on single faces (FaceId, size), below ElementSize
  /// (a larger one changes nothing). The face's own edges take the smallest size of their
  /// faces; its neighbours grade from it by GrowthRate; curvature and proximity may still ask
  /// for less. A face the model does not have is ignored with a warning.
  void AddFaceSize(double faceId, double size);
  void RemoveAllFaceSizes();
  int GetNumberOfFaceSizes() const { return static_cast<int>(this->FaceSizes.size()); }

  /// Optional input port 1, SizeField: any dataset whose point array SizeArray (default "Size")
  /// gives the wanted element size at its points, interpolated inside its cells; the size is
  /// the smallest of it and the other sizes, graded from the field's points by GrowthRate.
  void SetSizeFieldConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  vtkSetStringMacro(SizeArray);
  vtkGetStringMacro(SizeArray);

  /// Threads that mesh the faces (each face on one thread, merged in face order, so the mesh is
  /// the same whatever the number); 0 (default): one per core.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

protected:
  vtkBRepSurfaceMesh();
  ~vtkBRepSurfaceMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBRepSurfaceMesh(const vtkBRepSurfaceMesh&) = delete;
  void operator=(const vtkBRepSurfaceMesh&) = delete;

  int Order = 2;
  double ElementSize = 0.0;
  double MinElementSize = 0.0;
  double CurvatureElements = 12.0;
  double GrowthRate; // afm::defaultSurfaceGrowthRate
  int ElementsAcrossThickness = 2;
  std::vector<std::pair<int, double>> FaceSizes;
  char* SizeArray = nullptr;
  int NumberOfThreads = 0;
};

#endif
