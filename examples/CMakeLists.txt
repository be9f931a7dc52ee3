find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

add_executable(gcparam gcparam.cpp)
target_link_libraries(gcparam PRIVATE Global_conformal_parameterization::Core CLI11::CLI11 nlohmann_json::nlohmann_json
                      PNG::PNG)
if(GCP_WITH_HYPRE)
  target_link_libraries(gcparam PRIVATE Global_conformal_parameterization::HYPRE)
endif()

# One short program per task (the manual includes each), run by ctest on a
# bundled mesh (below); each exits with 1 if its result is not what it shows.
set(GCP_TASK_EXAMPLES period_matrix uv_map_to_obj custom_point_map choose_solver genus_zero_maps
                      atlas_geometry_image error_handling seam_mesh_parameterization)
foreach(example ${GCP_TASK_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Global_conformal_parameterization)
  target_compile_definitions(${example} PRIVATE GCP_DATA_DIR="${GCP_DATA_DIR}")
endforeach()

# Every example runs on a bundled mesh.
add_test(NAME example_gcparam_genus2
         COMMAND gcparam "${GCP_DATA_DIR}/eight.off" --report "${CMAKE_CURRENT_BINARY_DIR}/eight.json"
                 --uv "${CMAKE_CURRENT_BINARY_DIR}/eight_uv.obj")
add_test(NAME example_gcparam_torus
         COMMAND gcparam "${GCP_DATA_DIR}/torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/torus.json" --solver ldlt)
add_test(NAME example_gcparam_bordered
         COMMAND gcparam "${GCP_DATA_DIR}/chipped-torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/chipped.json")
add_test(NAME example_gcparam_sphere
         COMMAND gcparam "${GCP_DATA_DIR}/spot.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/spot.json"
                 --uv "${CMAKE_CURRENT_BINARY_DIR}/spot_sphere.off")
add_test(NAME example_gcparam_disk
         COMMAND gcparam "${GCP_DATA_DIR}/face.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/face.json")
add_test(NAME example_gcparam_atlas_genus2
         COMMAND gcparam "${GCP_DATA_DIR}/double-torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/double-torus.json"
                 --geometry-image 32 "${CMAKE_CURRENT_BINARY_DIR}/double-torus")
add_test(NAME example_gcparam_auto_holes
         COMMAND gcparam "${GCP_DATA_DIR}/spot.obj" --auto-holes 3 --report "${CMAKE_CURRENT_BINARY_DIR}/spot_holes.json")
# Invalid input: a clear message and a non-zero exit.
add_test(NAME example_gcparam_rejects_non_manifold COMMAND gcparam "${GCP_DATA_DIR}/fan3.obj")
set_tests_properties(example_gcparam_rejects_non_manifold PROPERTIES WILL_FAIL TRUE)

# gcparam_case(NAME [RC n|any] [INPUT file] [OUTPUT file] [ARGS ...] [CHECKS ...] [UTF8] [QUIET])
# runs gcparam INPUT --report NAME.json ARGS through cmake/GCPRunGcparam.cmake,
# which checks the exit status, that INPUT is unchanged, the report's values
# (CHECKS, "key.path=value" or "key.path~text"), OUTPUT's comment and, with
# QUIET, that nothing was written to standard error.
function(gcparam_case name)
  cmake_parse_arguments(C "UTF8;QUIET" "RC;INPUT;OUTPUT" "ARGS;CHECKS;LAUNCHER" ${ARGN})
  if(NOT DEFINED C_RC)
    set(C_RC 0)
  endif()
  set(report "${CMAKE_CURRENT_BINARY_DIR}/${name}.json")
  set(input "${C_INPUT}")
  if(C_UTF8)
    set(input INPUT)
  endif()
  string(REPLACE ";" "|" args "${input};--report;${report};${C_ARGS}")
  string(REPLACE ";" "|" checks "${C_CHECKS}")
  string(REPLACE ";" "|" launcher "${C_LAUNCHER}")
  add_test(NAME gcparam_${name}
           COMMAND "${CMAKE_COMMAND}" "-DGCPARAM=$<TARGET_FILE:gcparam>" "-DARGS=${args}" "-DEXPECT_RC=${C_RC}"
                   "-DINPUT=${C_INPUT}" "-DREPORT=${report}" "-DCHECKS=${checks}" "-DOUTPUT=${C_OUTPUT}"
                   "-DRENAME_INPUT_INVALID_UTF8=${C_UTF8}" "-DQUIET=${C_QUIET}" "-DLAUNCHER=${launcher}"
                   -P "${PROJECT_SOURCE_DIR}/cmake/GCPRunGcparam.cmake")
endfunction()
set(out "${CMAKE_CURRENT_BINARY_DIR}")

# Genus-0 maps: one-to-one, nothing error-like printed, options that do not
# apply named in the report.
gcparam_case(genus0_sphere_ignored_options QUIET INPUT "${GCP_DATA_DIR}/sphere.obj"
             ARGS --form optimal --atlas --uv "${out}/sphere_map.obj" OUTPUT "${out}/sphere_map.obj"
             CHECKS status=Success "method=sphere map" ignored_options.0=--form ignored_options.1=--atlas
                    "genus_zero.construction=linear conformal map" distortion.flipped_faces=0)
gcparam_case(genus0_disk_always QUIET INPUT "${GCP_DATA_DIR}/face.obj" ARGS --angle-optimization always
             CHECKS status=Success "method=disk map" genus_zero.angle_optimized=ON distortion.flipped_faces=0)
if(GCP_WITH_HYPRE)
  # The AMG solver in gcparam: converged solves in the report.
  gcparam_case(amg_solver QUIET INPUT "${GCP_DATA_DIR}/double-torus.obj" ARGS --solver amg
               CHECKS status=Success solver=amg amg.converged=ON amg.solves=4)
  # Two components with one MPI start for the process (MPI cannot start again).
  gcparam_case(amg_solver_two_components QUIET INPUT "${GCP_DATA_DIR}/hourglass_ico.obj"
               ARGS --repair --components all --solver amg
               CHECKS status=Success components.0.status=Success components.1.status=Success)
  # Under mpiexec, two ranks: rank 0 maps both components, both ranks solve.
  if(MPIEXEC_EXECUTABLE)
    gcparam_case(amg_solver_two_ranks INPUT "${GCP_DATA_DIR}/hourglass_ico.obj"
                 LAUNCHER ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${GCP_MPIEXEC_FLAGS}
                 ARGS --repair --components all --solver amg
                 CHECKS status=Success components.0.status=Success components.1.status=Success
                        components.0.amg.converged=ON components.0.amg.ranks=2)
    set_tests_properties(gcparam_amg_solver_two_ranks PROPERTIES
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endif()
endif()
# --solver auto, the default: a small closed mesh keeps the direct solver
# (the AMG solver is taken from a million faces of genus 1 on); "solver~l"
# holds for cholmod and ldlt, not for amg or auto.
gcparam_case(solver_auto_small_mesh QUIET INPUT "${GCP_DATA_DIR}/torus.obj"
             CHECKS status=Success solver_choice=auto "solver~l")
gcparam_case(forms_ignore_angle_optimization QUIET INPUT "${GCP_DATA_DIR}/torus.obj" ARGS --angle-optimization always
             CHECKS status=Success ignored_options.0=--angle-optimization)

# Polygons are triangulated, and the outputs say so.
gcparam_case(polygons_l_prism INPUT "${GCP_DATA_DIR}/l_prism.obj" ARGS --uv "${out}/l_prism.obj" OUTPUT "${out}/l_prism.obj"
             CHECKS status=Success input.file_faces=8 input.triangulated_faces=8 input.triangles_from_polygons=20
                    input.faces=20 input.vertices=12)
gcparam_case(quads_torus INPUT "${GCP_DATA_DIR}/quad_torus.off" ARGS --uv "${out}/quad_torus.obj" OUTPUT "${out}/quad_torus.obj"
             CHECKS status=Success input.triangulated_faces=288 input.faces=576 input.genus=1 distortion.flipped_faces=0)

# Each defect of the data folder: its code without --repair, a truthful
# repair report with it, and a map of the repaired mesh (some are disks
# without an interior vertex).
gcparam_case(fan3 RC 1 INPUT "${GCP_DATA_DIR}/fan3.obj" CHECKS "status=An edge is shared by more than two faces")
gcparam_case(fan3_repair INPUT "${GCP_DATA_DIR}/fan3.obj" ARGS --repair
             CHECKS repair.enabled=ON repair.steps.2.step=split_non_manifold repair.steps.2.non_manifold_edges=1
                    repair.steps.2.duplicated_points=4 repair.steps.5.component_sizes.2=1 input.faces=1)
gcparam_case(hourglass RC 1 INPUT "${GCP_DATA_DIR}/hourglass_ico.obj" CHECKS "message~vertex 22 is non-manifold")
gcparam_case(hourglass_repair_all INPUT "${GCP_DATA_DIR}/hourglass_ico.obj"
             ARGS --repair --components all --uv "${out}/hourglass.obj" OUTPUT "${out}/hourglass_component1.obj"
             CHECKS status=Success repair.steps.2.non_manifold_vertices=1 repair.steps.2.duplicated_points=1
                    repair.steps.5.component_sizes.0=20 repair.steps.5.component_sizes.1=20
                    components.0.input.faces=20 components.1.input.faces=20 components.1.status=Success)
gcparam_case(moebius RC 1 INPUT "${GCP_DATA_DIR}/moebius.obj"
             CHECKS "status=The surface is not orientable" input.triangulated_faces=224)
gcparam_case(moebius_repair RC 1 INPUT "${GCP_DATA_DIR}/moebius.obj" ARGS --repair
             CHECKS "status=The surface is not orientable" "message~no repair makes it orientable")
gcparam_case(degenerate RC 1 INPUT "${GCP_DATA_DIR}/degtri_four.off"
             CHECKS "message~face 0 (vertices 0, 1, 2) is degenerate")
gcparam_case(degenerate_repair INPUT "${GCP_DATA_DIR}/degtri_four.off" ARGS --repair
             CHECKS repair.steps.3.step=remove_degenerate_faces repair.steps.3.degenerate_faces=1 repair.steps.3.left=0
                    repair.steps.3.faces_removed=1 input.faces=3)
gcparam_case(teapot RC 1 INPUT "${GCP_DATA_DIR}/teapot.obj" CHECKS "message~5 connected components")
gcparam_case(teapot_repair INPUT "${GCP_DATA_DIR}/teapot.obj" ARGS --repair
             CHECKS status=Success input.faces=1128 repair.steps.5.component_sizes.4=216)
gcparam_case(teapot_components_all INPUT "${GCP_DATA_DIR}/teapot.obj" ARGS --components all --uv "${out}/teapot.obj"
             OUTPUT "${out}/teapot_component4.obj"
             CHECKS status=Success components.0.input.faces=1128 components.4.input.faces=216 components.4.status=Success)
gcparam_case(inverted RC 1 INPUT "${GCP_DATA_DIR}/inverted_triangles.obj"
             CHECKS "message~flipping 10408 of the 24685 faces")
gcparam_case(inverted_repair INPUT "${GCP_DATA_DIR}/inverted_triangles.obj" ARGS --repair
             CHECKS status=Success repair.steps.1.step=orient repair.steps.1.flipped_faces=10408 input.faces=24685)

# Reading: each problem its own message, and the I/O errors their status.
file(WRITE "${out}/empty.off" "")
file(WRITE "${out}/mesh.txt" "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
file(WRITE "${out}/huge.off" "OFF\n999999999 999999999 0\n0 0 0\n")
gcparam_case(read_missing RC 3 INPUT "" ARGS "${out}/does-not-exist.off"
             CHECKS "status=The file does not exist" "message~does-not-exist.off: no such file")
gcparam_case(read_empty RC 1 INPUT "${out}/empty.off" CHECKS "status=The file is empty")
gcparam_case(read_unknown_extension RC 1 INPUT "${out}/mesh.txt" CHECKS "message~look like OFF (.off)")
gcparam_case(read_huge_header RC 1 INPUT "${out}/huge.off"
             CHECKS "status=The file is malformed" "message~declares 999999999 vertices")
gcparam_case(read_invalid_utf8_name UTF8 INPUT "${GCP_DATA_DIR}/torus.obj" CHECKS status=Success)
if(EXISTS /dev/full)
  gcparam_case(write_uv_full RC 3 INPUT "${GCP_DATA_DIR}/torus.obj" ARGS --uv /dev/full
               CHECKS "status=I/O error" "message~cannot write /dev/full")
  add_test(NAME gcparam_write_report_full COMMAND gcparam "${GCP_DATA_DIR}/torus.obj" --report /dev/full)
  set_tests_properties(gcparam_write_report_full PROPERTIES PASS_REGULAR_EXPRESSION "cannot write /dev/full")
endif()

# A malformed command line is a usage error (2), whatever it is.
foreach(bad "--form;a,b" "--form;," "--form;1e999,0" "--form;1 2" "--form;0,0" "--geometry-image;16x;prefix"
            "--needle-ratio;0.5" "--merge-points;-1" "--no-such-option" "--max-memory;12Q" "--max-memory;-1")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  gcparam_case(usage${id} RC 2 INPUT "${GCP_DATA_DIR}/torus.obj" ARGS ${bad})
endforeach()

# The wall clock of the computation, and apart that of the file output.
gcparam_case(timings_total INPUT "${GCP_DATA_DIR}/eight.off" ARGS --uv "${out}/eight_timed.obj"
             CHECKS status=Success timings_ms.total~. timings_ms.file_output~. timings_ms.factorization~.)

# The same input gives the same report (but for its timings) and the same UV
# file, run after run.
add_test(NAME gcparam_same_report_twice
         COMMAND "${CMAKE_COMMAND}" "-DGCPARAM=$<TARGET_FILE:gcparam>" "-DINPUT=${GCP_DATA_DIR}/eight.off"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}" -P "${PROJECT_SOURCE_DIR}/cmake/GCPSameReport.cmake")

# --max-memory: an input that would need more is refused before it is read
# (from its size) or before it is mapped (from its triangles); 0 is no limit.
gcparam_case(max_memory_file RC 1 INPUT "${GCP_DATA_DIR}/torus.obj" ARGS --max-memory 1M
             CHECKS "status=Not enough memory" "message~reading")
gcparam_case(max_memory_triangles RC 1 INPUT "${GCP_DATA_DIR}/boot.obj" ARGS --max-memory 100M
             CHECKS "status=Not enough memory" "message~mapping")
gcparam_case(max_memory_unlimited INPUT "${GCP_DATA_DIR}/torus.obj" ARGS --max-memory 0 CHECKS status=Success)

# The fuzz corpus (test/fuzz/corpus/, written by test/fuzz/make_corpus.py):
# every input ends with a documented status, without a crash or a sanitizer
# report (in the sanitizer build) and a success without NaN; once as it is,
# once with --repair.
file(GLOB fuzz_inputs "${PROJECT_SOURCE_DIR}/test/fuzz/corpus/*")
foreach(input ${fuzz_inputs})
  get_filename_component(name "${input}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" id)
  gcparam_case(fuzz_${id} RC documented INPUT "${input}" ARGS --uv "${out}/fuzz_${id}.obj")
  gcparam_case(fuzz_repair_${id} RC documented INPUT "${input}" ARGS --repair)
endforeach()

# The shared real meshes, when present.
set(real "${GCP_SHARED_DATA_DIR}/real")
if(EXISTS "${real}/igl_horse_quad.obj")
  gcparam_case(real_horse_quad INPUT "${real}/igl_horse_quad.obj"
               CHECKS input.triangulated_faces=2398 input.faces=4796)
  gcparam_case(real_bunny_unused_points INPUT "${real}/c3d_stanford-bunny.obj"
               CHECKS status=Success input.unused_points=1113 input.vertices=34834 input.boundary_loops=5)
  gcparam_case(real_igea_strips INPUT "${real}/c3d_igea.ply"
               CHECKS "input.notes.0~decoded 35048 triangle strips" input.faces=268686)
  gcparam_case(real_multi_line_off INPUT "${real}/igl_inspired_mesh_quads_Conjugate.off"
               CHECKS "input.notes.0~1633 face records span several lines" input.triangulated_faces=1633)
  gcparam_case(real_camel_merge_repair INPUT "${real}/igl_camel_b.obj" ARGS --merge-points 0 --repair
               CHECKS repair.steps.0.step=merge_points repair.steps.0.merged_points=243
                      repair.steps.3.non_manifold_vertices=1)
  # The genus-0 meshes that crashed, got NaN or folded before the maps were
  # made one-to-one: each now maps without a face turned over.
  foreach(mesh cgal_regular_tetrahedron.off gc_tet.obj igl_cube.obj igl_2triangles.off igl_planexy.off
               igl_xcylinder.obj igl_decimated-knight.off igl_cow.off igl_camel_b.obj c3d_fandisk.obj c3d_homer.obj)
    string(MAKE_C_IDENTIFIER "${mesh}" id)
    gcparam_case(real_genus0_${id} QUIET INPUT "${real}/${mesh}" ARGS --uv "${out}/real_genus0_${id}.obj"
                 OUTPUT "${out}/real_genus0_${id}.obj" CHECKS status=Success distortion.flipped_faces=0)
  endforeach()
endif()
if(NOT GCP_SANITIZE) # the sanitizer build makes only gcparam
  foreach(example ${GCP_TASK_EXAMPLES})
    add_test(NAME example_${example} COMMAND ${example} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endforeach()
endif()

gcp_set_sanitizer_environment()
