<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- Not "IGESReader"/"STEPReader": ParaView 5.12 takes those names. -->
    <SourceProxy name="AFMIGESBRepReader" class="vtkIGESBRepReader" label="IGES B-Rep Reader">
      <Documentation
        short_help="Reads IGES, STEP and OCCT BRep CAD models as exact B-Rep solids."
        long_help="Reads a CAD model (IGES .igs/.iges, STEP .stp/.step, OCCT .brep) with OpenCASCADE.">
        Solids written as Manifold Solid B-Rep Objects (IGES 186) are kept as they are; loose and
        trimmed faces (IGES 144/143) are sewn with a tolerance relative to the model size and every
        shell that closes becomes a solid. Shapes that fail the B-Rep check are healed. The output
        shows each face as a display tessellation (blocks Solids &gt; Solid i &gt; Face k, Open Faces,
        Edges; cell arrays FaceId, SolidId, EdgeId) and carries the exact shape in the field-data
        string array "BRep", with the counts of solids, shells, faces, edges and free edges, the
        volume, the bounds and the length unit.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The CAD file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileFormat" command="SetFileFormat" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From extension"/>
          <Entry value="1" text="IGES"/>
          <Entry value="2" text="STEP"/>
          <Entry value="3" text="OCCT BRep"/>
        </EnumerationDomain>
        <Documentation>How to interpret the file. "From extension" picks IGES for .igs/.iges,
          STEP for .stp/.step and BRep for .brep (any case); files with other extensions are read
          as IGES.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SewingTolerance" command="SetSewingTolerance"
        number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-9" max="0.1"/>
        <Documentation>Largest gap closed when sewing loose faces into shells, relative to the
          bounding-box diagonal. Sewing tries 1/1000, 1/100, 1/10 of it and then the value itself,
          and keeps the first tolerance that leaves no free edge.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Heal" command="SetHeal" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Repair shapes that fail OpenCASCADE's B-Rep validity check (ShapeFix)
          before use.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputUnit" command="SetOutputUnit" number_of_elements="1"
        default_values="" panel_visibility="advanced">
        <Documentation>Length unit of the output coordinates: MM, CM, M, KM, UM, IN, FT, MIL.
          Empty (the default) keeps the unit written in the file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DisplayDeflection" command="SetDisplayDeflection"
        number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-5" max="0.1"/>
        <Documentation>Chordal deflection of the display tessellation, relative to the
          bounding-box diagonal. It only affects what is drawn; the exact shape is kept in the
          "BRep" field data for the meshers.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DisplayTessellation" command="SetDisplayTessellation"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Tessellate faces and edges for display (on by default). Each face and
          edge is tessellated in a worker process with a time limit; one that fails or runs out
          is drawn with a 10 times coarser deflection, then by its edges only, with a warning.
          Off, the output keeps its blocks without triangles or lines and the exact shape in
          field data, which is all the meshers need; changing it does not read the file
          again.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfFileReads" command="GetNumberOfFileReads"
        information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many times the file has been parsed, sewn and healed; updates that
          change neither the file nor the reading options reuse the previous read.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="igs iges IGS IGES Igs Iges step stp STEP STP brep BREP"
          file_description="CAD B-Rep models (IGES, STEP, OCCT BRep)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="AFMBRepSurfaceMesh" class="vtkBRepSurfaceMesh" label="B-Rep Surface Mesh">
      <Documentation
        short_help="Meshes every face of the exact B-Rep into size-controlled 3- or 6-node triangles."
        long_help="Builds the finite-element surface mesh of a CAD model read by the IGES B-Rep Reader.">
        Takes the exact shape from the input's "BRep" field data. Every B-Rep edge is discretized
        once, with the spacing of the size field along its arc length, and shared by its faces;
        every face is meshed in its parameter plane in the surface metric (frontal-Delaunay,
        then edge swaps and smoothing), so triangles are well shaped in 3D. The triangles of
        each solid form a closed, outward-oriented surface (checked, with the offending edges
        reported); a face shared by two solids is meshed once and output for each solid, oriented
        outwards for it. Order 2 gives 6-node triangles whose mid-side nodes lie on the edge curve
        (boundary edges) or on the surface. Cell arrays: FaceId, SolidId (-1 for faces of no
        solid), NormalizedRadiusRatio (2r/R) and MinAngle (degrees). A face that cannot be meshed
        is reported by FaceId and listed in the field array FailedFaces; the others are meshed.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
        <Documentation>The output of the IGES B-Rep Reader (any dataset whose field data holds
          the "BRep" string array).</Documentation>
      </InputProperty>
      <InputProperty name="SizeField" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Optional: any dataset whose point array SizeArray gives the wanted element
          size at its points (a source with a Calculator, the result of a previous solve),
          interpolated inside its cells. The surface size is the smallest of it and the other sizes, graded
          from the field's points by GrowthRate; outside its cells it asks for nothing.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SizeArray" command="SetSizeArray" number_of_elements="1"
        default_values="Size">
        <Documentation>The point array of the SizeField input that holds the wanted sizes (one
          component, in the model's length unit; values that are not positive ask for
          nothing).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder" number_of_elements="1"
        default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Linear (3-node)"/>
          <Entry value="2" text="Quadratic (6-node)"/>
        </EnumerationDomain>
        <Documentation>Triangle order: 6-node triangles carry the curved geometry into the
          10-node tetrahedra.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ElementSize" command="SetElementSize" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Target (largest) edge length, in the input's length unit (the reader's
          OutputUnit; by default the file's). 0 chooses 1/20 of the bounding-box
          diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinElementSize" command="SetMinElementSize"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smallest edge length the curvature refinement may ask for. 0 uses
          ElementSize / 100, and in a solid whose diagonal is smaller than ElementSize (a small
          part of a large assembly) 1/100 of that diagonal, so that its curvature and thin walls
          still size it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureElements" command="SetCurvatureElements"
        number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Elements per full turn (2π radians) of curvature: a hole of radius r gets
          edges no longer than 2πr / CurvatureElements. 0 turns curvature sizing off. This is
          how holes and fillets smaller than ElementSize are resolved.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrowthRate" command="SetGrowthRate" number_of_elements="1"
        default_values="1.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.01" max="10"/>
        <Documentation>Largest ratio between the sizes of neighbouring elements.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ElementsAcrossThickness" command="SetElementsAcrossThickness"
        number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Proximity sizing: where a solid's wall (the distance across the material,
          measured along the inward normal of the surface) is thinner than this many elements of
          the size the other settings give, elements there are made thickness / this long, so the
          wall gets this many elements across; the faces are then meshed a second time. Where that
          would be below MinElementSize the wall is left as it is and a warning names the solid,
          its thickness and the sizes that would mesh it well. In the same pass, where a face's
          own boundary curves come closer across the face than an element (a hole beside the
          face's edge or beside another hole, but not two edges meeting at a corner), the
          elements there get the gap's width, down to MinElementSize, so that the triangles
          between them are not needles. 0 turns both off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FaceSizes" command="AddFaceSize"
        clean_command="RemoveAllFaceSizes" repeat_command="1"
        number_of_elements_per_command="2" number_of_elements="0" use_index="0">
        <Documentation>Sizes of single faces: rows of (FaceId, size), the largest edge length
          on that face (the reader's FaceId; color the surface mesh by FaceId to find it). A
          face's own edges take the smallest size of their faces, its neighbours grade from it
          by GrowthRate, and curvature and proximity may still ask for less. A size above
          ElementSize changes nothing; a FaceId the model lacks is ignored with a
          warning.</Documentation>
        <Hints>
          <ShowComponentLabels>
            <ComponentLabel component="0" label="FaceId"/>
            <ComponentLabel component="1" label="Size"/>
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads that mesh faces in parallel, each face on one thread, the faces
          then put together in FaceId order, so the mesh is the same whatever the number. 0: one
          per core.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="AFMAdvancingFrontTetrahedralize" class="vtkAdvancingFrontTetrahedralize"
      label="Advancing Front Tetrahedralize">
      <Documentation
        short_help="Fills closed triangle surfaces with tetrahedra (edge-based advancing front)."
        long_help="Tetrahedralizes the volume enclosed by closed triangle surfaces with the edge-based advancing front method of Kim, Kwon, Chae and Shim (2002).">
        The input is any closed triangle surface (the B-Rep Surface Mesh output, or an STL or
        VTK surface): linear or quadratic triangles in one or more closed shells; a cell array
        SolidId groups shells into solids, each meshed on its own, and a shell inside another is a
        cavity. Triangles with a negative SolidId (faces of no solid) are left out, with a warning
        that names their faces and where they are open; an input of nothing else is an error. The
        front advances from the surface inwards, sharpest edge first, by the trimming,
        wedging, digging, splitting, local finishing and octahedral operators, each element
        passing the overlap, node-face distance and edge distance checks. Output port 0 is the
        tetrahedral mesh (4-node, or 10-node with the input's curved boundary mid-nodes) with the
        cell arrays NormalizedRadiusRatio (S = 3r/R: 1 for the regular tetrahedron, 0 when
        degenerate), MinDihedralAngle, MaxDihedralAngle (degrees), Volume, Operator (which
        operator made the element; names in the field array OperatorNames), SolidId and
        ScaledJacobian (of the curved element for 10-node cells: those are checked exactly and
        repaired by moving interior nodes, straightening a boundary edge only as the last
        resort) and BoundaryFaceId (per local face of the tet, the FaceId of the boundary triangle
        it is, -1 inside); field data summarises the quality. Output port 1 is the
        histogram of NormalizedRadiusRatio in ten bins of 0.1. Output port 2 (Boundary) is the
        boundary of the mesh as faces of its tets (6-node triangles for 10-node output) on the
        same points, with the cell arrays FaceId (the B-Rep face), SolidId, ElementId (the tet's
        index in port 0) and ElementFace (its local face, 0-3 in VTK's order): a face two solids
        share appears once for each. If a solid cannot be finished the
        remaining front is output as triangles (Operator -1) and an error says where.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A closed triangle surface (linear or quadratic triangles).</Documentation>
      </InputProperty>
      <InputProperty name="SizeField" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Optional: any dataset whose point array SizeArray gives the wanted element
          size at its points (a source with a Calculator, the result of a previous solve),
          interpolated inside its cells. The interior size is the smallest of it and the other sizes, graded
          from the field's points by GrowthRate; outside its cells it asks for nothing.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SizeArray" command="SetSizeArray" number_of_elements="1"
        default_values="Size">
        <Documentation>The point array of the SizeField input that holds the wanted sizes (one
          component, in the model's length unit; values that are not positive ask for
          nothing).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Follow input"/>
          <Entry value="1" text="Linear (4-node)"/>
          <Entry value="2" text="Quadratic (10-node)"/>
        </EnumerationDomain>
        <Documentation>Element order. "Follow input" gives 10-node tetrahedra for quadratic
          triangles and 4-node ones for linear triangles. Interior mid-nodes sit at edge
          midpoints; boundary mid-nodes are the input's.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ElementSize" command="SetElementSize" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest element size in the interior. 0 (default) takes the size from
          the surface triangles only, graded into the interior by GrowthRate.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrowthRate" command="SetGrowthRate" number_of_elements="1"
        default_values="1.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10"/>
        <Documentation>Largest ratio between the sizes of neighbouring elements going from the
          surface into the interior.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Optimize" command="SetOptimize" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Improve the mesh after the advancing front: quality-driven smoothing of
          interior nodes (a node moves only if the worst S around it improves), 2-3 / 3-2 swaps
          and edge removal, and removal of interior nodes whose elements are poor (edge
          collapse, only when the worst S there improves). Surface nodes and faces never change,
          so the mesh keeps conforming to the input. The cell array Optimized marks the elements
          it changed; elements made by a swap or a node removal have the Operator named
          "Swap".</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OptimizationPasses" command="SetOptimizationPasses"
        number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Number of optimization passes (a smoothing sweep, then swap
          sweeps).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads that mesh solids in parallel; spare threads mesh a big solid's
          front in boxes at once (a solid of more than about 120 000 elements) and run its
          optimizer. The mesh is the same whatever the number. 0: one per core.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MemoryReserve" command="SetMemoryReserve"
        number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1"/>
        <Documentation>Free memory (MB) below which meshing stops with an error rather than
          risk the kernel's out-of-memory killer. -1: the environment variable
          AFM_MEMORY_RESERVE_MB, else 3% of the machine's memory and at least 256 MB; 0: no
          guard.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Quality Histogram" index="1"/>
      <OutputPort name="Boundary" index="2"/>
      <Hints>
        <ShowInMenu category="Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="CalculiXInpWriter" class="vtkCalculiXInpWriter"
      label="CalculiX/Abaqus Input Writer">
      <Documentation short_help="Write 4- or 10-node tetrahedra as a CalculiX/Abaqus .inp file.">
        Writes the tetrahedra of Advancing Front Tetrahedralize (port 0) as CalculiX/Abaqus model
        data, for a deck to *INCLUDE (no *STEP is written): *NODE (NSET=NALL), *ELEMENT TYPE=C3D4
        or C3D10 with ELSET=SOLID_k per SolidId k, ELSET EALL, and for every B-Rep face k
        (BoundaryFaceId) a node set FACE_k and an element-face surface S_FACE_k (CalculiX's face
        numbers S1-S4). Node n is point n-1, element e is cell e-1. A mesh with anything but
        tetrahedra (an unfinished front's triangles) is refused and nothing is written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tetrahedral mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The .inp file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="inp" file_description="CalculiX/Abaqus input (tetrahedra)"/>
      </Hints>
    </WriterProxy>
    <WriterProxy name="GmshMeshWriter" class="vtkGmshMeshWriter" label="Gmsh Mesh Writer">
      <Documentation short_help="Write 4- or 10-node tetrahedra as a Gmsh MSH 4.1 file.">
        Writes the tetrahedra of Advancing Front Tetrahedralize (port 0) as a Gmsh MSH 4.1 ASCII
        file: one volume entity and physical group SOLID_k (tag k+1) per SolidId k, one surface
        entity and physical group FACE_k (tag k+1) per B-Rep face k (BoundaryFaceId) holding its
        boundary triangles, in Gmsh's node order. A mesh with anything but tetrahedra (an
        unfinished front's triangles) is refused and nothing is written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tetrahedral mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The .msh file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="msh" file_description="Gmsh MSH 4.1 (tetrahedra)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
