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
</ServerManagerConfiguration>
