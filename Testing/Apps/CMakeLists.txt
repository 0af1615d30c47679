# Command-line tests of `selfsim`: success paths check the output, error paths check the exit
# code and that stderr says what went wrong.
set(data "${PROJECT_SOURCE_DIR}/Data")
set(scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${scratch}")
file(MAKE_DIRECTORY "${scratch}/semantic")
set(run "${CMAKE_CURRENT_SOURCE_DIR}/RunCommand.cmake")

function (selfsim_app_test name)
  cmake_parse_arguments(arg "FAIL" "STDOUT;STDERR;WRITE_FILE;WRITE_CONTENT;CHECK_FILE;CHECK_REGEX;REMOVE_FILE"
    "COMMAND;FIXTURES_SETUP;FIXTURES_REQUIRED" ${ARGN})
  # Arguments travel as one |-separated string: a ;-list would be split by add_test.
  string(REPLACE ";" "|" command "$<TARGET_FILE:selfsim>;${arg_COMMAND}")
  set(defines "-DCOMMAND=${command}")
  if (arg_FAIL)
    list(APPEND defines "-DEXPECT_FAILURE=ON")
  endif ()
  foreach (key STDOUT STDERR)
    if (DEFINED arg_${key})
      list(APPEND defines "-D${key}_REGEX=${arg_${key}}")
    endif ()
  endforeach ()
  if (DEFINED arg_WRITE_FILE)
    list(APPEND defines "-DWRITE_FILE=${arg_WRITE_FILE}" "-DWRITE_CONTENT=${arg_WRITE_CONTENT}")
  endif ()
  if (DEFINED arg_REMOVE_FILE)
    list(APPEND defines "-DREMOVE_FILE=${arg_REMOVE_FILE}")
  endif ()
  if (DEFINED arg_CHECK_FILE)
    list(APPEND defines "-DCHECK_FILE=${arg_CHECK_FILE}" "-DCHECK_REGEX=${arg_CHECK_REGEX}")
  endif ()
  add_test(NAME "selfsim.${name}" COMMAND "${CMAKE_COMMAND}" ${defines} -P "${run}")
  set_tests_properties("selfsim.${name}" PROPERTIES LABELS "app")
  if (arg_FIXTURES_SETUP)
    set_tests_properties("selfsim.${name}" PROPERTIES FIXTURES_SETUP "${arg_FIXTURES_SETUP}")
  endif ()
  if (arg_FIXTURES_REQUIRED)
    set_tests_properties("selfsim.${name}" PROPERTIES FIXTURES_REQUIRED "${arg_FIXTURES_REQUIRED}")
  endif ()
endfunction ()

selfsim_app_test(info.text COMMAND info "${data}/human_man.obj"
  STDOUT "vertices +6890.*faces +13776.*orientation +consistent, outward.*genus +0")
selfsim_app_test(info.json COMMAND info --json "${data}/footbones.ply"
  STDOUT "\"NumberOfComponents\": 26,.*\"Genus\": 0,.*\"OrientationConsistent\": true")
selfsim_app_test(info.strips COMMAND info "${data}/hand_lowres_strips.vtp"
  STDOUT "faces +1602.*boundary loops +1")
selfsim_app_test(info.nonmanifold COMMAND info --json "${data}/nonmanifold_tetrahedra.off"
  STDOUT "\"NumberOfNonManifoldEdges\": 1,.*\"NumberOfNonManifoldVertices\": 3,.*\"Genus\": -1")
selfsim_app_test(version COMMAND --version STDOUT "selfsim 0\\.1\\.0")

foreach (extension vtp vtk ply obj stl off)
  selfsim_app_test(convert.${extension} COMMAND convert "${data}/hand_lowres.obj"
    "${scratch}/hand.${extension}" STDERR "wrote" FIXTURES_SETUP "converted.${extension}")
  selfsim_app_test(convert.${extension}.info COMMAND info "${scratch}/hand.${extension}"
    STDOUT "vertices +810.*faces +1602.*boundary loops +1" FIXTURES_REQUIRED "converted.${extension}")
endforeach ()
selfsim_app_test(convert.repair COMMAND convert --repair "${data}/joint.off" "${scratch}/joint.vtp"
  STDERR "wrote" FIXTURES_SETUP converted.repair)
selfsim_app_test(convert.repair.info COMMAND info "${scratch}/joint.vtp" STDOUT "genus +2"
  FIXTURES_REQUIRED converted.repair)

# Signatures.
selfsim_app_test(sdf COMMAND sdf "${data}/joint.off" -o "${scratch}/joint_sdf.vtp" --rays 32
  --normalized STDERR "wrote" FIXTURES_SETUP sdf.written)
selfsim_app_test(sdf.info COMMAND info "${scratch}/joint_sdf.vtp" STDOUT "genus +2"
  FIXTURES_REQUIRED sdf.written)
selfsim_app_test(sdf.perface COMMAND sdf "${data}/hand_lowres.obj" -o "${scratch}/hand_sdf.vtp"
  --per-face --cone 90 --quiet)
selfsim_app_test(ssds COMMAND ssds "${data}/joint.off" -o "${scratch}/joint_ssds.vtp" --scales 12
  --grid paper --rays 16 STDERR "wrote")
selfsim_app_test(ssds.preset COMMAND ssds "${data}/joint.off" -o "${scratch}/joint_ssds_paper.vtp"
  --preset paper --scales 5 --quiet)
selfsim_app_test(eigen COMMAND eigen "${data}/joint.off" -o "${scratch}/joint_eigen.vtp" --eigenpairs 20
  STDERR "wrote" FIXTURES_SETUP eigen.written)
selfsim_app_test(hks COMMAND hks "${data}/joint.off" -o "${scratch}/joint_hks.vtp" --eigenpairs 30
  --scales 8 --quiet)
selfsim_app_test(wks COMMAND wks "${data}/hand_lowres.obj" -o "${scratch}/hand_wks.vtp" --eigenpairs 30
  --scales 8 STDERR "wrote")
selfsim_app_test(error.eigen.range FAIL COMMAND eigen "${data}/joint.off" -o "${scratch}/x.vtp"
  --eigenpairs 0 STDERR "eigenpairs")
selfsim_app_test(error.ssds.grid FAIL COMMAND ssds "${data}/joint.off" -o "${scratch}/x.vtp"
  --grid cubic STDERR "grid")
selfsim_app_test(error.sdf.missing FAIL COMMAND sdf "${scratch}/none.off" -o "${scratch}/x.vtp"
  STDERR "no such file")

# Errors: non-zero exit, a message on stderr.
selfsim_app_test(error.nocommand FAIL COMMAND "" STDERR "subcommand")
selfsim_app_test(error.missing FAIL COMMAND info "${scratch}/missing.obj" STDERR "error: .*no such file")
selfsim_app_test(error.extension FAIL COMMAND convert "${data}/joint.off" "${scratch}/joint.xyz"
  STDERR "unknown extension")
selfsim_app_test(error.malformed FAIL COMMAND info "${scratch}/malformed.off"
  WRITE_FILE "${scratch}/malformed.off" WRITE_CONTENT "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"
  STDERR "error: .*malformed.off, line 6: face 0: vertex index '7' is not in .0, 3.")
selfsim_app_test(error.nan FAIL COMMAND info "${scratch}/nan.off"
  WRITE_FILE "${scratch}/nan.off" WRITE_CONTENT "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"
  STDERR "non-finite coordinates")
selfsim_app_test(error.lines FAIL COMMAND info "${scratch}/lines.vtk"
  WRITE_FILE "${scratch}/lines.vtk"
  WRITE_CONTENT "# vtk DataFile Version 3.0\nlines\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 1 1 0\nLINES 1 4\n3 0 1 2\n"
  STDERR "no polygons")
selfsim_app_test(error.repeated FAIL COMMAND info "${scratch}/repeated.off"
  WRITE_FILE "${scratch}/repeated.off" WRITE_CONTENT "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n4 1 3 3 2\n"
  STDERR "repeat a point id")

# Similarity maps: a query with a labels file committed to a model, then scenario B's second
# query reading it; malformed labels and unknown arrays are refused.
# A rerun starts without the previous run's model (its checksum would not match a new signature).
add_test(NAME selfsim.similar.clean COMMAND "${CMAKE_COMMAND}" -E rm -f "${scratch}/joint_model.json")
set_tests_properties(selfsim.similar.clean PROPERTIES LABELS "app" FIXTURES_SETUP similar.clean)
selfsim_app_test(similar.signature COMMAND hks "${data}/joint.off" -o "${scratch}/joint_similar_hks.vtp"
  --eigenpairs 60 --scales 40 -q FIXTURES_SETUP similar.signature)
selfsim_app_test(similar.commit COMMAND similar "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/labels.txt" -o "${scratch}/joint_similar.vtp"
  --model "${scratch}/joint_model.json" --commit
  WRITE_FILE "${scratch}/labels.txt" WRITE_CONTENT "# joint\nsimilar: 0 1 2 3\ndissimilar: 200 201\n"
  STDOUT "scale .*interval .*similar vertices [0-9]+ of 221" STDERR "1 committed sets"
  FIXTURES_REQUIRED "similar.signature;similar.clean" FIXTURES_SETUP similar.model)
selfsim_app_test(similar.model COMMAND similar "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/labels.json" -o "${scratch}/joint_similar2.vtp"
  --model "${scratch}/joint_model.json"
  WRITE_FILE "${scratch}/labels.json" WRITE_CONTENT "{\"similar\": [50, 51]}"
  STDOUT "similar vertices [0-9]+ of 221" FIXTURES_REQUIRED similar.model)
selfsim_app_test(similar.malformed FAIL COMMAND similar "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/bad_labels.txt" -o "${scratch}/bad.vtp"
  WRITE_FILE "${scratch}/bad_labels.txt" WRITE_CONTENT "similar: 5 x\n"
  STDERR "malformed: line 1: 'x' is not a cell id" FIXTURES_REQUIRED similar.signature)
selfsim_app_test(similar.noarray FAIL COMMAND similar "${scratch}/joint_similar_hks.vtp"
  --labels NoSuchArray -o "${scratch}/bad.vtp"
  STDERR "neither a labels file nor a cell array" FIXTURES_REQUIRED similar.signature)
selfsim_app_test(similar.nosignature FAIL COMMAND similar "${data}/joint.off"
  --labels "${scratch}/labels.txt" -o "${scratch}/bad.vtp"
  STDERR "no multi-scale signature" FIXTURES_REQUIRED similar.model)


# Segmentation: the similarity query of similar.commit, segmented, with pieces and with the
# saved model; weights pass through; a query without similar labels is refused.
selfsim_app_test(segment.pieces COMMAND segment "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/segment_labels.txt" -o "${scratch}/joint_segments.vtp" --pieces
  WRITE_FILE "${scratch}/segment_labels.txt" WRITE_CONTENT "similar: 0 1 2 3\ndissimilar: 200 201\n"
  STDOUT "segments [1-9][0-9]*\ncells per segment [0-9]" STDERR "joint_segments_segment0.vtp"
  FIXTURES_REQUIRED similar.signature)
selfsim_app_test(segment.model COMMAND segment "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/segment_labels.json" -o "${scratch}/joint_segments_model.vtp"
  --model "${scratch}/joint_model.json" --outside-weight 2 --dihedral-weight 0.5
  --similar-weight 0 --length-weight 1
  WRITE_FILE "${scratch}/segment_labels.json" WRITE_CONTENT "{\"similar\": [50, 51]}"
  STDOUT "segments [1-9]" FIXTURES_REQUIRED similar.model)
selfsim_app_test(segment.nosimilar FAIL COMMAND segment "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/segment_dissimilar.txt" -o "${scratch}/bad_segments.vtp"
  WRITE_FILE "${scratch}/segment_dissimilar.txt" WRITE_CONTENT "dissimilar: 200\n"
  STDERR "no similar label" FIXTURES_REQUIRED similar.signature)
selfsim_app_test(segment.badweight FAIL COMMAND segment "${scratch}/joint_similar_hks.vtp"
  --labels "${scratch}/segment_labels.txt" -o "${scratch}/bad_segments.vtp" --outside-weight x
  STDERR "outside-weight" FIXTURES_REQUIRED similar.signature)
# Ring descriptors: the catalogue, a run (SDF computed on the way), bad names.
selfsim_app_test(rings.list COMMAND rings --list
  STDOUT "DP-MIN\n.*ND-HIST\n.*Mean-SAL\n.*SDF-AS\nLEN\nAREA\nFIT\nANCE\nMOV")
selfsim_app_test(rings.run COMMAND rings "${data}/joint.off" --descriptors "ND-HIST,Mean-DIST,SDF-VERT,LEN"
  -o "${scratch}/joint_rings.vtp" --rings 3 -q FIXTURES_SETUP rings.run)
selfsim_app_test(rings.geodesic COMMAND rings "${data}/joint.off" --descriptors "ND-HIST,FIT,ANCE"
  --sampler geodesic -o "${scratch}/joint_rings_geodesic.vtp" --rings 3 -q)
selfsim_app_test(rings.expmap COMMAND rings "${data}/joint.off" --descriptors "DP-MMA,Mean-SAL"
  --sampler expmap -o "${scratch}/joint_rings_expmap.vtp" --rings 2)
selfsim_app_test(rings.badsampler FAIL COMMAND rings "${data}/joint.off" --sampler spiral
  -o "${scratch}/bad_rings.vtp" STDERR "sampler")
selfsim_app_test(rings.unknown FAIL COMMAND rings "${data}/joint.off" --descriptors ND-FOO
  -o "${scratch}/bad_rings.vtp" STDERR "unknown descriptor 'ND-FOO'")
selfsim_app_test(rings.toolarge FAIL COMMAND rings "${data}/joint.off" --spacing 1000
  -o "${scratch}/bad_rings.vtp" STDERR "exceeds the mesh's bounding-box diagonal")

# Geodesic fans and editing every similar place (the joint: 1,200 vertices).
selfsim_app_test(fans.run COMMAND fans "${data}/joint.off" -o "${scratch}/joint_fans.vtp"
  --spokes 10 --samples 5 --extent 0.05 -q CHECK_FILE "${scratch}/joint_fans.vtp"
  CHECK_REGEX "Name=\"FanValues\" NumberOfComponents=\"150\"")
selfsim_app_test(fans.badsignal FAIL COMMAND fans "${data}/joint.off" -o "${scratch}/bad_fans.vtp"
  --signal "geometry,NoSuchArray" STDERR "neither 'geometry' nor a point array")
selfsim_app_test(edit.paint COMMAND edit paint "${data}/joint.off" --at 10 --extent 0.05
  --colour 1 0 0 -o "${scratch}/joint_painted.vtp" CHECK_FILE "${scratch}/joint_painted.vtp"
  CHECK_REGEX "Name=\"Colour\" NumberOfComponents=\"3\"" STDERR "paint at vertex 10 with alpha")
selfsim_app_test(edit.deform COMMAND edit deform "${data}/joint.off" --at 10 --extent 0.05
  --height 0.01 -o "${scratch}/joint_deformed.vtp" CHECK_FILE "${scratch}/joint_deformed.vtp"
  CHECK_REGEX "SimilarityDisplacement")
selfsim_app_test(edit.smooth COMMAND edit smooth "${data}/joint.off" --at 10 --extent 0.05
  --strength 0.3 -q -o "${scratch}/joint_smoothed.vtp" CHECK_FILE "${scratch}/joint_smoothed.vtp"
  CHECK_REGEX "SimilarityDisplacement")
selfsim_app_test(edit.badvertex FAIL COMMAND edit paint "${data}/joint.off" --at 999999
  -o "${scratch}/bad_edit.vtp" STDERR "is not a point of the input")
selfsim_app_test(edit.badoperation FAIL COMMAND edit twist "${data}/joint.off" --at 1
  -o "${scratch}/bad_edit.vtp" STDERR "twist")

# The semantic descriptor of the joint in three labelled parts (Testing/Data/joint_labels.txt),
# with the metric from one point; a labels file for another mesh is refused.
selfsim_app_test(semantic.run COMMAND semantic "${data}/joint.off"
  --labels "${PROJECT_SOURCE_DIR}/Testing/Data/joint_labels.txt" --from 5 -q
  -o "${scratch}/joint_semantic.vtp" CHECK_FILE "${scratch}/joint_semantic.vtp"
  CHECK_REGEX "Name=\"SemanticDistance\" NumberOfComponents=\"3\".*Name=\"SemanticMetric\"")
selfsim_app_test(semantic.exact COMMAND semantic "${data}/joint.off"
  --labels "${PROJECT_SOURCE_DIR}/Testing/Data/joint_labels.txt" --exact --label-set "joint,first"
  -q -o "${scratch}/joint_semantic_exact.vtp" CHECK_FILE "${scratch}/joint_semantic_exact.vtp"
  CHECK_REGEX "ComponentName0=\"joint\"")
selfsim_app_test(semantic.badlabels FAIL COMMAND semantic "${data}/human_man.obj"
  --labels "${PROJECT_SOURCE_DIR}/Testing/Data/joint_labels.txt" -o "${scratch}/bad_semantic.vtp"
  STDERR "faces have no label")
selfsim_app_test(semantic.nonmanifold FAIL COMMAND semantic "${data}/nonmanifold_tetrahedra.off"
  --labels "${PROJECT_SOURCE_DIR}/Testing/Data/nonmanifold_labels.txt"
  -o "${scratch}/nonmanifold_semantic.vtp" STDERR "1 non-manifold edges")

# The semantic labeling: a classifier trained on the labelled joint, the joint's segments
# labelled with it and evaluated; a file that is not a classifier, and leave-one-out with one
# mesh, are refused.
set(joint_labels "${PROJECT_SOURCE_DIR}/Testing/Data/joint_labels.txt")
selfsim_app_test(label.train COMMAND label train --manifest "${scratch}/joint_manifest.csv"
  -o "${scratch}/joint_classifier.json" --trees 20 -q
  WRITE_FILE "${scratch}/joint_manifest.csv" WRITE_CONTENT "${data}/joint.off,${joint_labels},Joint"
  CHECK_FILE "${scratch}/joint_classifier.json" CHECK_REGEX "selfsim-semantic-classifier"
  FIXTURES_SETUP label.train)
selfsim_app_test(label.infer COMMAND label infer "${data}/joint.off"
  --segments "labels:${joint_labels}" --classifier "${scratch}/joint_classifier.json" -q
  -o "${scratch}/joint_labeled.vtp" CHECK_FILE "${scratch}/joint_labeled.vtp"
  CHECK_REGEX "Name=\"SemanticSegmentProbabilities\""
  FIXTURES_REQUIRED label.train)
selfsim_app_test(label.evaluate COMMAND label evaluate --manifest "${scratch}/joint_manifest.csv"
  --classifier "${scratch}/joint_classifier.json" -q STDOUT "Joint +1 +[0-9.]+ +[0-9.]+"
  FIXTURES_REQUIRED label.train)
selfsim_app_test(label.badclassifier FAIL COMMAND label infer "${data}/joint.off"
  --segments "labels:${joint_labels}" --classifier "${joint_labels}" -o "${scratch}/bad_label.vtp"
  STDERR "not a SelfSim classifier")
selfsim_app_test(label.leaveoneout.onemesh FAIL COMMAND label evaluate --leave-one-out
  --manifest "${scratch}/joint_manifest.csv" -q STDERR "at least two training meshes"
  FIXTURES_REQUIRED label.train)
# One label leaves a classifier nothing to choose; a mesh labelled with another label set is not
# one the classifier can be evaluated on.
selfsim_app_test(label.train.onelabel FAIL COMMAND label train
  --manifest "${scratch}/joint_one_label.csv" -o "${scratch}/one_label_classifier.json" -q
  WRITE_FILE "${scratch}/joint_one_label.csv"
  WRITE_CONTENT "${data}/joint.off,${PROJECT_SOURCE_DIR}/Testing/Data/joint_one_label.txt,Joint"
  STDERR "at least two labels")
selfsim_app_test(label.evaluate.otherlabels FAIL COMMAND label evaluate
  --manifest "${scratch}/joint_other_labels.csv" --classifier "${scratch}/joint_classifier.json" -q
  WRITE_FILE "${scratch}/joint_other_labels.csv"
  WRITE_CONTENT "${data}/joint.off,${PROJECT_SOURCE_DIR}/Testing/Data/joint_labels_other.txt,Joint"
  STDERR "another label set" FIXTURES_REQUIRED label.train)

# Reduction: fit and save a transform, apply it from the file; a transform for another
# descriptor is refused.
selfsim_app_test(reduce.fit COMMAND reduce "${scratch}/joint_rings.vtp" --descriptor ND_HIST
  --fit "${scratch}/joint_nd_hist.json" -o "${scratch}/joint_reduced.vtp" --components 2 -q
  FIXTURES_REQUIRED rings.run FIXTURES_SETUP reduce.fit)
selfsim_app_test(reduce.apply COMMAND reduce "${scratch}/joint_rings.vtp" --descriptor ND_HIST
  --apply "${scratch}/joint_nd_hist.json" -o "${scratch}/joint_reduced2.vtp" -q
  FIXTURES_REQUIRED reduce.fit)
selfsim_app_test(reduce.mismatch FAIL COMMAND reduce "${scratch}/joint_rings.vtp"
  --descriptor Mean_DIST --apply "${scratch}/joint_nd_hist.json" -o "${scratch}/bad_reduced.vtp"
  STDERR "is for 'ND_HIST'" FIXTURES_REQUIRED reduce.fit)

# The stability study: a CSV row per mesh, descriptor and variant; unknown variants refused.
selfsim_app_test(study.stability COMMAND study stability "${data}/joint.off" -o "${scratch}/joint_stability.csv"
  --descriptors ND-HIST,Mean-VERT --variants decimate30,noise0.001 -q)
selfsim_app_test(study.badvariant FAIL COMMAND study stability "${data}/joint.off"
  -o "${scratch}/bad_stability.csv" --variants blur3 STDERR "Unknown variant 'blur3'")

# The study charts (the survey's Figures 2 and 3) against baselines in Testing/Data/Baseline;
# they need a display (the test script runs ctest under xvfb-run), and say so without one.
set(baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
selfsim_app_test(study.stability.chart COMMAND study stability "${data}/joint.off"
  -o "${scratch}/chart_stability.csv" --chart "${scratch}/stability_chart.png"
  --descriptors ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,Mean-VERT,Gauss-VERT
  --variants decimate60,noise0.001,smooth3 -q FIXTURES_SETUP stability.chart)
add_test(NAME selfsim.study.stability.chart.image COMMAND selfsimImageRegression
    "${scratch}/stability_chart.png"
    -V "${baselines}/stability_chart.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(selfsim.study.stability.chart.image PROPERTIES LABELS "app;image"
  FIXTURES_REQUIRED stability.chart)
add_test(NAME selfsim.study.chart.nodisplay COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY
  "$<TARGET_FILE:selfsim>" study stability "${data}/joint.off" -o "${scratch}/nodisplay.csv"
  --chart "${scratch}/nodisplay.png" --descriptors ND-HIST --variants noise0.001 -q)
set_tests_properties(selfsim.study.chart.nodisplay PROPERTIES LABELS "app" WILL_FAIL ON)

# The sensitivity study: the same mesh twice (once converted), three sets of one vertex on
# each: congruent, so rank 0 and spread 0; neighbouring vertices on one mesh, with the chart;
# bad points files.
selfsim_app_test(study.sensitivity COMMAND study sensitivity "${data}/hand_lowres.obj"
  "${scratch}/hand.vtp" --points "${scratch}/hand_points.csv" --descriptors ND-HIST,Mean-AS
  -o "${scratch}/hand_sensitivity.csv" -q
  WRITE_FILE "${scratch}/hand_points.csv"
  WRITE_CONTENT "mesh,vertex,set\nhand_lowres.obj,10,tip\nhand.vtp,10,tip\n0,400,palm\n1,400,palm\n0,700,wrist\n1,700,wrist\n"
  CHECK_FILE "${scratch}/hand_sensitivity.csv"
  CHECK_REGEX "descriptor,spread,rank,spread_relative,rank_relative\nND-HIST,[0-9.e-]+,0,[0-9.e-]+,0\nMean-AS,[0-9.e-]+,0,"
  FIXTURES_REQUIRED converted.vtp)
selfsim_app_test(study.sensitivity.chart COMMAND study sensitivity "${data}/hand_lowres.obj"
  --points "${scratch}/hand_neighbours.csv" --descriptors ND-HIST,DP-HIST,Mean-HIST,Gauss-VERT
  -o "${scratch}/hand_neighbours.csv.out" --chart "${scratch}/sensitivity_chart.png" -q
  WRITE_FILE "${scratch}/hand_neighbours.csv"
  WRITE_CONTENT "0,10,a
0,20,a
0,400,b
0,410,b
0,700,c
0,710,c
0,100,d
0,120,d
"
  CHECK_FILE "${scratch}/hand_neighbours.csv.out" CHECK_REGEX "ND-HIST,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+\nDP-HIST"
  FIXTURES_SETUP sensitivity.chart)
add_test(NAME selfsim.study.sensitivity.chart.image COMMAND selfsimImageRegression
    "${scratch}/sensitivity_chart.png"
    -V "${baselines}/sensitivity_chart.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(selfsim.study.sensitivity.chart.image PROPERTIES LABELS "app;image"
  FIXTURES_REQUIRED sensitivity.chart)
selfsim_app_test(study.sensitivity.badmesh FAIL COMMAND study sensitivity "${data}/hand_lowres.obj"
  --points "${scratch}/bad_points.csv" -o "${scratch}/bad_sensitivity.csv"
  WRITE_FILE "${scratch}/bad_points.csv" WRITE_CONTENT "foot.obj,1,a\nfoot.obj,2,a\n"
  STDERR "'foot.obj' is none of the meshes")
selfsim_app_test(study.sensitivity.badvertex FAIL COMMAND study sensitivity "${data}/hand_lowres.obj"
  --points "${scratch}/bad_vertex.csv" -o "${scratch}/bad_sensitivity.csv"
  WRITE_FILE "${scratch}/bad_vertex.csv" WRITE_CONTENT "0,1,a\n0,99999,a\n"
  STDERR "vertex 99999 is not a point of mesh 0")

# Curve propagation: a ring around the head of the bundled man (HKS), projected onto the
# surface; a missing signature and a missing curve file.
selfsim_app_test(curves.signature COMMAND hks "${data}/human_man.obj" -o "${scratch}/man_hks.vtp"
  --eigenpairs 60 --scales 20 -q FIXTURES_SETUP curves.signature)
selfsim_app_test(curves.run COMMAND curves "${scratch}/man_hks.vtp" --curve "${scratch}/head_ring.vtk"
  --signature HKS -k 3 --seeds 200 -o "${scratch}/man_suggestions.vtp"
  --source "${scratch}/man_source.vtp"
  WRITE_FILE "${scratch}/head_ring.vtk"
  WRITE_CONTENT "# vtk DataFile Version 3.0\nring\nASCII\nDATASET POLYDATA\nPOINTS 16 float\n0.0900 1.6000 0.0200 0.0831 1.6000 0.0544 0.0636 1.6000 0.0836 0.0344 1.6000 0.1031 0.0000 1.6000 0.1100 -0.0344 1.6000 0.1031 -0.0636 1.6000 0.0836 -0.0831 1.6000 0.0544 -0.0900 1.6000 0.0200 -0.0831 1.6000 -0.0144 -0.0636 1.6000 -0.0436 -0.0344 1.6000 -0.0631 -0.0000 1.6000 -0.0700 0.0344 1.6000 -0.0631 0.0636 1.6000 -0.0436 0.0831 1.6000 -0.0144\nLINES 1 18\n17 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 0\n"
  STDERR "[1-3] suggestions?.*wrote" FIXTURES_SETUP curves.run FIXTURES_REQUIRED curves.signature)
selfsim_app_test(curves.nosignature FAIL COMMAND curves "${scratch}/man_hks.vtp"
  --curve "${scratch}/head_ring.vtk" --signature NoSuch -o "${scratch}/bad_curves.vtp"
  STDERR "no point array 'NoSuch'" FIXTURES_REQUIRED curves.signature)
selfsim_app_test(curves.nocurve FAIL COMMAND curves "${data}/human_man.obj"
  --curve "${scratch}/no_such_curve.vtp" -o "${scratch}/bad_curves.vtp" STDERR "no such file")

# Curve files, feedback into a model and geometry transfer: the suggestions as JSON read back
# as a source; one accepted and one rejected suggestion labeled and committed in a new model,
# the accepted curve written as OBJ, a template copied onto it; feedback needs --model.
selfsim_app_test(curves.json COMMAND curves "${scratch}/man_hks.vtp" --curve "${scratch}/man_source.vtp"
  --signature HKS -k 3 --seeds 200 -o "${scratch}/man_suggestions.json"
  --source "${scratch}/man_source.json"
  CHECK_FILE "${scratch}/man_suggestions.json"
  CHECK_REGEX "\"format\": \"selfsim-surface-curves\".*\"closed\":true,\"energy\":[-+.e0-9]+,\"rank\":0, \"points\""
  FIXTURES_SETUP curves.json FIXTURES_REQUIRED "curves.signature;curves.run")
selfsim_app_test(curves.feedback COMMAND curves "${scratch}/man_hks.vtp"
  --curve "${scratch}/man_source.json" --signature HKS -k 3 --seeds 200
  -o "${scratch}/man_next.vtp" --model "${scratch}/man_curve_model.json" --accept 0 --reject 1
  --commit --accepted "${scratch}/man_accepted.obj" --template "${data}/joint.off"
  --transfer "${scratch}/man_transferred.vtp" REMOVE_FILE "${scratch}/man_curve_model.json"
  STDERR "labeled 1 accepted and 1 rejected suggestions.*committed.*wrote.*man_transferred.*suggestions?.*wrote.*man_next"
  CHECK_FILE "${scratch}/man_accepted.obj" CHECK_REGEX "^# selfsim surface curves[^\n]*\n(v [^\n]+\n)+l [0-9 ]+\n$"
  FIXTURES_SETUP curves.feedback FIXTURES_REQUIRED "curves.signature;curves.json")
selfsim_app_test(curves.feedback.model COMMAND info "${scratch}/man_hks.vtp"
  CHECK_FILE "${scratch}/man_curve_model.json"
  CHECK_REGEX "\"faces\": [0-9]+,\n *\"similar\": .\n *[0-9]+"
  FIXTURES_REQUIRED curves.feedback)
selfsim_app_test(curves.feedback.committed COMMAND info "${scratch}/man_hks.vtp"
  CHECK_FILE "${scratch}/man_curve_model.json" CHECK_REGEX "\"relationSets\": .\n *{"
  FIXTURES_REQUIRED curves.feedback)
selfsim_app_test(curves.feedback.nomodel FAIL COMMAND curves "${scratch}/man_hks.vtp"
  --curve "${scratch}/man_source.json" --signature HKS --accept 0 -o "${scratch}/bad_curves.vtp"
  STDERR "give --model" FIXTURES_REQUIRED curves.json)
selfsim_app_test(curves.feedback.badindex FAIL COMMAND curves "${scratch}/man_hks.vtp"
  --curve "${scratch}/man_source.json" --signature HKS -k 2 --seeds 100 --accept 5
  --model "${scratch}/bad_curve_model.json" -o "${scratch}/bad_curves.vtp"
  STDERR "no curve 5" FIXTURES_REQUIRED curves.json)

# The studio, headless: scenario A on the bundled creature (finger similar, toe dissimilar)
# replayed from a stroke file; the classification checked against the fingers, the
# screenshot against its baseline.
find_program(SELFSIM_XVFB_RUN_STUDIO xvfb-run)
set(studio_launcher "")
if (SELFSIM_XVFB_RUN_STUDIO)
  set(studio_launcher "${SELFSIM_XVFB_RUN_STUDIO}" -a)
endif ()
# A copy of the creature in the scratch folder: the first run caches its signature next to it,
# the second (studio.tools) opens it from the cache.
configure_file("${data}/creature.vtp" "${scratch}/creature.vtp" COPYONLY)
add_test(NAME studio.scenario_a
  COMMAND ${studio_launcher} $<TARGET_FILE:selfsim-studio> "${scratch}/creature.vtp" --scales 20
    --play "${PROJECT_SOURCE_DIR}/Testing/Data/studio_scenario_a.txt" --width 800 --height 600
    --screenshot "${scratch}/studio_scenario_a.png" --save "${scratch}/studio_scenario_a.vtp"
    --output-dir "${scratch}")
set_tests_properties(studio.scenario_a PROPERTIES LABELS "app;render"
  PASS_REGULAR_EXPRESSION "similar vertices: [0-9]+ of 18630.*similar vertices: [0-9]+ of 18630.*screenshot"
  FIXTURES_SETUP studio.scenario_a)
if (SELFSIM_WRAP_PYTHON)
  add_test(NAME studio.scenario_a.classification COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/check_studio_scenario.py" "${scratch}/studio_scenario_a.vtp")
  set_tests_properties(studio.scenario_a.classification PROPERTIES LABELS "app"
    FIXTURES_REQUIRED studio.scenario_a)
endif ()
add_test(NAME studio.scenario_a.image COMMAND selfsimImageRegression
    "${scratch}/studio_scenario_a.png"
    -V "${baselines}/studio_scenario_a.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(studio.scenario_a.image PROPERTIES LABELS "app;image"
  FIXTURES_REQUIRED studio.scenario_a)
# The fan mode, headless: a fingertip clicked, every similar tip painted, pushed, smoothed, the
# smoothing undone, the edited mesh saved.
add_test(NAME studio.fans
  COMMAND ${studio_launcher} $<TARGET_FILE:selfsim-studio> "${scratch}/creature.vtp" --scales 20
    --play "${PROJECT_SOURCE_DIR}/Testing/Data/studio_fans.txt" --width 800 --height 600
    --output-dir "${scratch}" --screenshot "${scratch}/studio_fans.png")
set_tests_properties(studio.fans PROPERTIES LABELS "app;render"
  FIXTURES_REQUIRED studio.scenario_a FIXTURES_SETUP studio.fans
  PASS_REGULAR_EXPRESSION "fan vertex [0-9]+: [0-9]+ similar vertices.*fan edit b.*fan edit drag.*fan edit Up.*fan edit o.*wrote [^\n]*creature_edited.vtp.*screenshot")
add_test(NAME studio.fans.image COMMAND selfsimImageRegression
    "${scratch}/studio_fans.png"
    -V "${baselines}/studio_fans.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(studio.fans.image PROPERTIES LABELS "app;image" FIXTURES_REQUIRED studio.fans)
# The semantic mode, headless, with the creature's part labels (body, finger, toe), after a fan
# paint: a fingertip clicked (all four weigh alike), extruded; the isoline through the finger's
# middle, extruded; the label toe, smoothed; the tip again, noise; five undos, back past the
# fan paint (the descriptor is made again); the edited mesh saved.
add_test(NAME studio.semantic
  COMMAND ${studio_launcher} $<TARGET_FILE:selfsim-studio> "${scratch}/creature.vtp" --scales 20
    --play "${PROJECT_SOURCE_DIR}/Testing/Data/studio_semantic.txt" --width 800 --height 600
    --semantic-labels "${PROJECT_SOURCE_DIR}/Testing/Data/creature_labels.txt"
    --output-dir "${scratch}/semantic" --screenshot "${scratch}/studio_semantic.png")
set_tests_properties(studio.semantic PROPERTIES LABELS "app;render"
  FIXTURES_REQUIRED studio.scenario_a FIXTURES_SETUP studio.semantic
  PASS_REGULAR_EXPRESSION "fan edit b.*semantic descriptor: 3 labels.*semantic weight from vertex [0-9]+: [0-9]+.*semantic edit extrude at vertex.*inside isoline.*semantic edit extrude.*semantic weight of label toe.*semantic edit smooth of label toe.*semantic edit noise at vertex.*semantic edit undone.*semantic edit undone.*semantic edit undone.*semantic edit undone.*semantic edit undone\nsemantic descriptor: 3 labels.*semantic weight from vertex.*wrote [^\n]*creature_edited.vtp.*screenshot"
  FAIL_REGULAR_EXPRESSION "ERR\\||no semantic weight|no semantic descriptor")
add_test(NAME studio.semantic.image COMMAND selfsimImageRegression
    "${scratch}/studio_semantic.png"
    -V "${baselines}/studio_semantic.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(studio.semantic.image PROPERTIES LABELS "app;image"
  FIXTURES_REQUIRED studio.semantic)
# The other tools, headless: segment and back, save the model, commit, a curve along a finger,
# four placements, accept one, export the labelled mesh and the accepted curve, the help.
add_test(NAME studio.tools
  COMMAND ${studio_launcher} $<TARGET_FILE:selfsim-studio> "${scratch}/creature.vtp" --scales 20
    --play "${PROJECT_SOURCE_DIR}/Testing/Data/studio_tools.txt" --width 800 --height 600
    --model "${scratch}/studio_model.json" --output-dir "${scratch}"
    --screenshot "${scratch}/studio_tools.png")
set_tests_properties(studio.tools PROPERTIES LABELS "app;render"
  FIXTURES_REQUIRED studio.scenario_a
  PASS_REGULAR_EXPRESSION "SSDS from [^\n]*creature.ssds.vtp.*segments: [1-9].*saved model [^\n]*studio_model.json.*committed sets: 1.*suggestions: 4.*wrote [^\n]*creature_labelled.vtp.*wrote [^\n]*creature_accepted_curves.json.*screenshot")

# selfsim batch: serial, resumed, killed and resumed, shards and (with MPI) mpirun -np 2 give the
# same bytes; a failing subject fails alone.
set(batch_mpirun "")
if (SELFSIM_HAVE_MPI AND SELFSIM_MPIEXEC)
  set(batch_mpirun "${SELFSIM_MPIEXEC}")
endif ()
add_test(NAME selfsim.batch COMMAND "${Python3_EXECUTABLE}"
  "${CMAKE_CURRENT_SOURCE_DIR}/check_batch.py" "$<TARGET_FILE:selfsim>" "${data}" "${scratch}"
  "${batch_mpirun}")
set_tests_properties(selfsim.batch PROPERTIES LABELS "app" TIMEOUT 300)

# The messy InVesalius CT cranium (393 components, strips, inconsistent orientation) goes through
# the same repair without manual steps: one component, consistent and outward.
set(cranium "${PROJECT_SOURCE_DIR}/../shared/data/invesalius-examples/surface_0.vtp")
if (EXISTS "${cranium}")
  selfsim_app_test(convert.cranium COMMAND convert --repair --largest-component "${cranium}"
    "${scratch}/cranium.vtp" STDERR "wrote" FIXTURES_SETUP converted.cranium)
  selfsim_app_test(convert.cranium.info COMMAND info "${scratch}/cranium.vtp"
    STDOUT "vertices +175987.*connected components +1\n.*duplicate vertices +0.*orientation +consistent, outward"
    FIXTURES_REQUIRED converted.cranium)
endif ()
# GIfTI and FreeSurfer through convert.
selfsim_app_test(convert.gifti COMMAND convert "${data}/hand_lowres.obj" "${scratch}/hand.surf.gii.gz"
  STDERR "wrote" FIXTURES_SETUP converted.gifti)
selfsim_app_test(convert.gifti.info COMMAND info "${scratch}/hand.surf.gii.gz"
  STDOUT "vertices +810.*faces +1602" FIXTURES_REQUIRED converted.gifti)
selfsim_app_test(convert.freesurfer COMMAND convert "${data}/joint.off" "${scratch}/lh.white"
  STDERR "wrote" FIXTURES_SETUP converted.freesurfer)
selfsim_app_test(convert.freesurfer.info COMMAND info "${scratch}/lh.white"
  STDOUT "genus +2" FIXTURES_REQUIRED converted.freesurfer)

# Nothing lost: selfsim convert killed at random moments while it replaces a file, for every
# format it writes; the file is always the whole old or the whole new version.
add_test(NAME selfsim.atomic_writes COMMAND "${Python3_EXECUTABLE}"
  "${CMAKE_CURRENT_SOURCE_DIR}/check_atomic_writes.py" "$<TARGET_FILE:selfsim>" "${data}"
  "${scratch}")
set_tests_properties(selfsim.atomic_writes PROPERTIES LABELS "app" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAIL:")

# Out of memory (Reliability.md "Limits"): under a 1 GiB address-space limit an SSDS of 10,000
# scales cannot allocate its result; the program says so in one line, exits 1 and writes
# nothing. Not under the sanitizers, which reserve terabytes of address space.
if (NOT CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  add_test(NAME selfsim.out_of_memory COMMAND /bin/sh -c
    "rm -f \"$2\"; (ulimit -v 1000000 && exec \"$0\" ssds \"$1\" --scales 10000 -o \"$2\" -q) 2>&1; \
code=$?; if [ -e \"$2\" ]; then echo \"output written\"; fi; echo \"exit $code.\""
    $<TARGET_FILE:selfsim> "${data}/creature.vtp" "${scratch}/out_of_memory.vtp")
  # OpenBLAS sizes its start-up buffers by its thread count, and under too small a limit it
  # retries forever: one thread, and a timeout.
  set_tests_properties(selfsim.out_of_memory PROPERTIES LABELS "app" TIMEOUT 120
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "selfsim: error: out of memory: [^\n]*\nexit 1\\."
    FAIL_REGULAR_EXPRESSION "output written")
endif ()

# The bad-input catalogue (Documentation/Reliability.md "Bad inputs"): every subcommand and the
# studio on each kind of bad input, one test per row; each checks no crash, an error line, no
# partial output, the inputs untouched, and that the document says what the commands did.
set(catalogue "${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py")
set(catalogue_arguments --selfsim "$<TARGET_FILE:selfsim>" --studio "$<TARGET_FILE:selfsim-studio>"
  --data "${data}" --work "${scratch}/bad_inputs")
add_test(NAME selfsim.bad_input.prepare COMMAND "${Python3_EXECUTABLE}" "${catalogue}"
  ${catalogue_arguments} --prepare)
set_tests_properties(selfsim.bad_input.prepare PROPERTIES LABELS "app"
  FIXTURES_SETUP bad_input.base)
# The rows are the script's: a new row needs a new configure, which editing the script triggers.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${catalogue}")
execute_process(COMMAND "${Python3_EXECUTABLE}" "${catalogue}" --selfsim - --studio - --data -
  --work - --list OUTPUT_VARIABLE catalogue_rows RESULT_VARIABLE listed)
if (NOT listed EQUAL 0)
  message(WARNING "bad_inputs.py --list failed (it needs python3-vtk9): no selfsim.bad_input tests")
  set(catalogue_rows "")
endif ()
string(REPLACE "\n" ";" catalogue_rows "${catalogue_rows}")
foreach (row IN LISTS catalogue_rows)
  if (row STREQUAL "")
    continue ()
  endif ()
  add_test(NAME selfsim.bad_input.${row} COMMAND ${studio_launcher} "${Python3_EXECUTABLE}"
    "${catalogue}" ${catalogue_arguments} --row ${row}
    --check "${PROJECT_SOURCE_DIR}/Documentation/Reliability.md")
  set_tests_properties(selfsim.bad_input.${row} PROPERTIES LABELS "app;render" TIMEOUT 600
    FIXTURES_REQUIRED bad_input.base)
endforeach ()
