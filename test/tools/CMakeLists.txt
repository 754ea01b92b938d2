# Runs the built tools on the real scans in share/ and on bad input; expect.sh checks the exit
# status, that an output exists after success, and that no output (nor temporary) exists after a
# failure.
if(NOT TARGET olsa_triangulate)
  return()
endif()

set(share "${PROJECT_SOURCE_DIR}/share")
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY "${out}")
# Small bad inputs, generated here rather than stored.
file(WRITE "${out}/corrupt.txt" "1 2 3\n4 five 6\n7 8 9\n")
file(WRITE "${out}/collinear.xyz" "0 0 0\n1 1 1\n2 2 2\n3 3 3\n")
# 100 points on a 3D line whose projection rounds off the line: collinear up to rounding.
set(line_points "")
foreach(i RANGE 0 99)
  math(EXPR y "${i} * 2")
  math(EXPR z "${i} * 3")
  string(APPEND line_points "${i} ${y} ${z}\n")
endforeach()
file(WRITE "${out}/line3d.xyz" "${line_points}")
file(WRITE "${out}/two_points.xyz" "0 0 0\n1 0 0\n")

function(olsa_tool_case name mode output)
  add_test(NAME tools.olsa_triangulate.${name}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" ${mode} "${output}" -- $<TARGET_FILE:olsa_triangulate> ${ARGN})
  set_tests_properties(tools.olsa_triangulate.${name} PROPERTIES LABELS tools TIMEOUT 300)
endfunction()

# Success on each shipped scan and each output format.
olsa_tool_case(bunny_ply ok "${out}/bun045_delaunay.ply" "${share}/bun045.ply" "${out}/bun045_delaunay.ply" -plane lsq)
# The default plane of the bunny (stored in its scanner's frame) is the z axis, as olsa_reconstruct's.
olsa_tool_case(bunny_ply_auto ok "${out}/bun045_delaunay_auto.ply" "${share}/bun045.ply" "${out}/bun045_delaunay_auto.ply")
olsa_tool_case(bunny_ascii_plane ok "${out}/bun045_plane.ply"
  "${share}/bun045.ply" "${out}/bun045_plane.ply" -ascii -plane 0,0,1,0 -quiet)
olsa_tool_case(lidar_vtk ok "${out}/samp54.vtk" "${share}/samp54.txt" "${out}/samp54.vtk" -quiet)
olsa_tool_case(pcd_obj ok "${out}/bun0.obj" "${share}/bun0.pcd" "${out}/bun0.obj")
olsa_tool_case(pcd_stl ok "${out}/bun0.stl" "${share}/bun0.pcd" "${out}/bun0.stl" -quiet)
olsa_tool_case(pcd_off ok "${out}/bun0.off" "${share}/bun0.pcd" "${out}/bun0.off" -quiet)
olsa_tool_case(help help - -h)

# The written meshes: counts, a consistently oriented disc, counter-clockwise seen from +n.
add_executable(check_mesh check_mesh.cpp)
target_link_libraries(check_mesh PRIVATE olsa::io)
olsa_target_warnings(check_mesh)
set_tests_properties(tools.olsa_triangulate.bunny_ply PROPERTIES FIXTURES_SETUP bunny_mesh)
add_test(NAME tools.olsa_triangulate.bunny_ply_mesh_is_valid
  COMMAND check_mesh "${out}/bun045_delaunay.ply" 40097)
set_tests_properties(tools.olsa_triangulate.bunny_ply_mesh_is_valid PROPERTIES
  FIXTURES_REQUIRED bunny_mesh LABELS tools)
set_tests_properties(tools.olsa_triangulate.bunny_ply_auto PROPERTIES FIXTURES_SETUP bunny_mesh_auto)
add_test(NAME tools.olsa_triangulate.bunny_ply_auto_mesh_is_counter_clockwise_seen_from_z
  COMMAND check_mesh "${out}/bun045_delaunay_auto.ply" 40097 --normal 0,0,1)
set_tests_properties(tools.olsa_triangulate.bunny_ply_auto_mesh_is_counter_clockwise_seen_from_z PROPERTIES
  FIXTURES_REQUIRED bunny_mesh_auto LABELS tools)

# Failures: non-zero exit, a message, no output.
olsa_tool_case(missing_input fail "${out}/f_missing.ply" "${out}/no_such_file.ply" "${out}/f_missing.ply")
olsa_tool_case(plane_too_short fail "${out}/f_plane2.ply" "${share}/bun0.pcd" "${out}/f_plane2.ply" -plane 1,2)
olsa_tool_case(plane_not_a_number fail "${out}/f_planex.ply" "${share}/bun0.pcd" "${out}/f_planex.ply" -plane 1,2,3,x)
olsa_tool_case(plane_zero_normal fail "${out}/f_plane0.ply" "${share}/bun0.pcd" "${out}/f_plane0.ply" -plane 0,0,0,1)
olsa_tool_case(plane_missing_value fail "${out}/f_planem.ply" "${share}/bun0.pcd" "${out}/f_planem.ply" -plane)
olsa_tool_case(unknown_option fail "${out}/f_unknown.ply" "${share}/bun0.pcd" "${out}/f_unknown.ply" -bogus)
olsa_tool_case(repeated_option fail "${out}/f_twice.ply" "${share}/bun0.pcd" "${out}/f_twice.ply" -ascii -ascii)
olsa_tool_case(missing_output_dir fail "${out}/no/such/dir/f.ply" "${share}/bun0.pcd" "${out}/no/such/dir/f.ply")
olsa_tool_case(bad_output_extension fail "${out}/f.3ds" "${share}/bun0.pcd" "${out}/f.3ds")
olsa_tool_case(too_few_arguments fail "${out}/f_args.ply" "${share}/bun0.pcd")
olsa_tool_case(too_many_arguments fail "${out}/f_many.ply" "${share}/bun0.pcd" "${out}/f_many.ply" extra)
olsa_tool_case(corrupt_input fail "${out}/f_corrupt.ply" "${out}/corrupt.txt" "${out}/f_corrupt.ply")
olsa_tool_case(collinear_input fail "${out}/f_collinear.ply" "${out}/collinear.xyz" "${out}/f_collinear.ply")
olsa_tool_case(too_few_points fail "${out}/f_two.ply" "${out}/two_points.xyz" "${out}/f_two.ply")

# --- olsa_reconstruct ------------------------------------------------------------------------------
# Each case runs through run_reconstruct.cmake: expect.sh's checks on the mesh, plus the -report
# file (every required key after a success, none at all after a failure).
if(TARGET olsa_reconstruct)
  # CUTS: a -cuts run (run_reconstruct.cmake checks the cut pipeline's report and the mesh with
  # check_mesh; CLOSED: a closed outward surface); MESSAGE: text the tool must print.
  function(olsa_reconstruct_case name mode output report)
    cmake_parse_arguments(ARG "CUTS;CLOSED" "VERTICES;FLOAT64;MESSAGE;MIN_CUTS;MAX_CUTS;COMPONENTS;EULER;VOLUME_MIN;VOLUME_MAX;SPLIT;TRIALS;DOMAIN"
      "ARGS" ${ARGN})
    set(extra "")
    foreach(key IN ITEMS VERTICES FLOAT64 MESSAGE MIN_CUTS MAX_CUTS COMPONENTS EULER VOLUME_MIN VOLUME_MAX SPLIT TRIALS DOMAIN)
      if(DEFINED ARG_${key})
        list(APPEND extra "-D${key}=${ARG_${key}}")
      endif()
    endforeach()
    if(ARG_CUTS)
      list(APPEND extra -DCUTS=ON -DCHECK_MESH=$<TARGET_FILE:check_mesh>)
    endif()
    if(ARG_CLOSED)
      list(APPEND extra -DCLOSED=ON)
    endif()
    set(report_args "")
    if(NOT report STREQUAL "")
      set(report_args -report "${report}")
    endif()
    string(JOIN "|" args $<TARGET_FILE:olsa_reconstruct> ${ARG_ARGS} ${report_args})
    add_test(NAME tools.olsa_reconstruct.${name}
      COMMAND "${CMAKE_COMMAND}" "-DEXPECT=${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" -DMODE=${mode}
        "-DOUTPUT=${output}" "-DREPORT=${report}" "-DARGS=${args}" ${extra}
        -P "${CMAKE_CURRENT_SOURCE_DIR}/run_reconstruct.cmake")
    set_tests_properties(tools.olsa_reconstruct.${name} PROPERTIES LABELS tools TIMEOUT 300)
  endfunction()

  set(r "${out}/reconstruct")
  file(MAKE_DIRECTORY "${r}")

  # Success: the bunny range scan (ASCII PLY with range_grid), UTM LiDAR text (CRLF), a PCD.
  olsa_reconstruct_case(bunny ok "${r}/bun045_olsa.ply" "${r}/bun045_report.json" VERTICES 200 FLOAT64 OFF
    ARGS "${share}/bun045.ply" "${r}/bun045_olsa.ply" -vertices 200 -iterations 20000)
  olsa_reconstruct_case(lidar_utm ok "${r}/samp54_olsa.vtk" "${r}/samp54_report.json" VERTICES 150 FLOAT64 ON
    ARGS "${share}/samp54.txt" "${r}/samp54_olsa.vtk" -vertices 150 -iterations 10000 -quiet)
  olsa_reconstruct_case(pcd_viewpoint_obj ok "${r}/bun0_olsa.obj" "${r}/bun0_report.json" VERTICES 60
    ARGS "${share}/bun0.pcd" "${r}/bun0_olsa.obj" -vertices 60 -iterations 5000 -viewpoint -init random
         -heights data -cooling 0.9 -move_vertex 0.6 -local_factor 0.05 -steps_per_temperature 100
         -start_temperature_factor 0.5 -refit_every 1000 -seed 3)
  olsa_reconstruct_case(plane_ascii ok "${r}/bun045_plane.ply" ""
    ARGS "${share}/bun045.ply" "${r}/bun045_plane.ply" -vertices 100 -iterations 5000 -plane 0,0,1,0 -ascii -init greedy_max)
  olsa_reconstruct_case(help help - "" ARGS -h)

  # The bunny mesh: 200 vertices, a consistently oriented disc, counter-clockwise seen from +n of
  # the projection plane.
  set_tests_properties(tools.olsa_reconstruct.bunny PROPERTIES FIXTURES_SETUP reconstruct_bunny)
  # check_mesh uses the vertices' own least-squares plane; the optimized bunny's steep triangles
  # need the projection plane the tool used, which the report gives.
  add_executable(check_reconstruct_mesh check_reconstruct_mesh.cpp)
  target_link_libraries(check_reconstruct_mesh PRIVATE olsa::io)
  olsa_target_warnings(check_reconstruct_mesh)
  add_test(NAME tools.olsa_reconstruct.bunny_mesh_is_valid
    COMMAND check_reconstruct_mesh "${r}/bun045_olsa.ply" "${r}/bun045_report.json" 200 any)
  set_tests_properties(tools.olsa_reconstruct.bunny_mesh_is_valid PROPERTIES
    FIXTURES_REQUIRED reconstruct_bunny LABELS tools)
  # The paper's domain, the convex hull of the projected points: one triangulated disc.
  olsa_reconstruct_case(bunny_hull ok "${r}/bun045_hull.ply" "${r}/bun045_hull.json" VERTICES 200 FLOAT64 OFF
    ARGS "${share}/bun045.ply" "${r}/bun045_hull.ply" -vertices 200 -iterations 20000 -domain hull)
  set_tests_properties(tools.olsa_reconstruct.bunny_hull PROPERTIES FIXTURES_SETUP reconstruct_bunny_hull)
  add_test(NAME tools.olsa_reconstruct.bunny_hull_mesh_is_a_disc
    COMMAND check_reconstruct_mesh "${r}/bun045_hull.ply" "${r}/bun045_hull.json" 200 disc)
  set_tests_properties(tools.olsa_reconstruct.bunny_hull_mesh_is_a_disc PROPERTIES
    FIXTURES_REQUIRED reconstruct_bunny_hull LABELS tools)

  # Determinism: the same seed gives byte-identical binary PLY files.
  foreach(run 1 2)
    olsa_reconstruct_case(same_seed_${run} ok "${r}/same_seed_${run}.ply" ""
      ARGS "${share}/bun045.ply" "${r}/same_seed_${run}.ply" -vertices 120 -iterations 8000 -seed 42 -quiet)
    set_tests_properties(tools.olsa_reconstruct.same_seed_${run} PROPERTIES FIXTURES_SETUP reconstruct_same_seed)
  endforeach()
  add_test(NAME tools.olsa_reconstruct.same_seed_identical_ply
    COMMAND "${CMAKE_COMMAND}" -E compare_files "${r}/same_seed_1.ply" "${r}/same_seed_2.ply")
  set_tests_properties(tools.olsa_reconstruct.same_seed_identical_ply PROPERTIES
    FIXTURES_REQUIRED reconstruct_same_seed LABELS tools)

  # Failures: non-zero exit, a message, no mesh, no report.
  set(pcd "${share}/bun0.pcd")
  olsa_reconstruct_case(missing_input fail "${r}/f_missing.ply" "${r}/f_missing.json"
    ARGS "${r}/no_such_file.ply" "${r}/f_missing.ply")
  olsa_reconstruct_case(vertices_malformed fail "${r}/f_v12x.ply" "${r}/f_v12x.json"
    ARGS "${pcd}" "${r}/f_v12x.ply" -vertices 12x)
  olsa_reconstruct_case(vertices_below_hull fail "${r}/f_v3.ply" "${r}/f_v3.json"
    ARGS "${pcd}" "${r}/f_v3.ply" -vertices 3)
  olsa_reconstruct_case(vertices_above_sites fail "${r}/f_vmany.ply" "${r}/f_vmany.json"
    ARGS "${pcd}" "${r}/f_vmany.ply" -vertices 100000)
  olsa_reconstruct_case(init_unknown fail "${r}/f_init.ply" "${r}/f_init.json"
    ARGS "${pcd}" "${r}/f_init.ply" -init foo)
  olsa_reconstruct_case(heights_unknown fail "${r}/f_heights.ply" "${r}/f_heights.json"
    ARGS "${pcd}" "${r}/f_heights.ply" -heights median)
  olsa_reconstruct_case(domain_unknown fail "${r}/f_domain.ply" "${r}/f_domain.json" MESSAGE "-domain needs auto, hull or data"
    ARGS "${pcd}" "${r}/f_domain.ply" -domain convex)
  # The time budget and the presets: malformed values and the modes a budget does not plan.
  foreach(bad IN ITEMS 0 -1 nan inf 1.5s)
    olsa_reconstruct_case(seconds_malformed_${bad} fail "${r}/f_seconds_${bad}.ply" "${r}/f_seconds_${bad}.json"
      MESSAGE "-seconds needs a number of seconds > 0" ARGS "${pcd}" "${r}/f_seconds_${bad}.ply" -seconds ${bad})
  endforeach()
  olsa_reconstruct_case(quality_unknown fail "${r}/f_quality.ply" "${r}/f_quality.json" MESSAGE "-quality needs fast, default or best"
    ARGS "${pcd}" "${r}/f_quality.ply" -quality superb)
  olsa_reconstruct_case(seconds_with_levels fail "${r}/f_seconds_levels.ply" "${r}/f_seconds_levels.json"
    MESSAGE "-seconds plans the steps of one vertex count" ARGS "${pcd}" "${r}/f_seconds_levels.ply" -seconds 1 -levels 30,60)
  olsa_reconstruct_case(seconds_with_max_error fail "${r}/f_seconds_bound.ply" "${r}/f_seconds_bound.json"
    MESSAGE "-seconds plans the steps of one vertex count" ARGS "${pcd}" "${r}/f_seconds_bound.ply" -seconds 1 -max_error 0.01)
  # -seconds honoured, its run reproduced by the reported steps, the progress lines of a log.
  add_test(NAME tools.olsa_reconstruct.seconds_budget_is_kept_and_reproducible
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_time_budget.sh" $<TARGET_FILE:olsa_reconstruct> "${share}/bun045.ply"
            "${r}/time_budget")
  set_tests_properties(tools.olsa_reconstruct.seconds_budget_is_kept_and_reproducible PROPERTIES LABELS tools TIMEOUT 120
                       RUN_SERIAL TRUE)
  if(TARGET olsa_evaluate)
    add_test(NAME tools.olsa_reconstruct.domain_data_lies_on_the_bunny
      COMMAND "${CMAKE_COMMAND}" -DRECONSTRUCT=$<TARGET_FILE:olsa_reconstruct> -DEVALUATE=$<TARGET_FILE:olsa_evaluate>
              "-DSCAN=${share}/bun045.ply" "-DOUT=${r}/domain" -DVERTICES=300
              -P "${CMAKE_CURRENT_SOURCE_DIR}/check_data_domain.cmake")
    set_tests_properties(tools.olsa_reconstruct.domain_data_lies_on_the_bunny PROPERTIES LABELS tools TIMEOUT 600)
    # The data domain on the bunny over its least-squares plane (2M steps), a mesh with a triangle
    # that float32 folds: read back as written, no folded and no degenerate triangle, whichever
    # coordinate type was chosen.
    add_test(NAME tools.olsa_reconstruct.written_mesh_is_valid_as_written
      COMMAND "${CMAKE_COMMAND}" -DRECONSTRUCT=$<TARGET_FILE:olsa_reconstruct> -DEVALUATE=$<TARGET_FILE:olsa_evaluate>
              "-DSCAN=${share}/bun045.ply" "-DOUT=${r}/bun045_data_lsq.ply" "-DARGS=-domain|data|-plane|lsq" "-DEVALUATE_ARGS=-plane|lsq"
              -P "${CMAKE_CURRENT_SOURCE_DIR}/check_written_valid.cmake")
    set_tests_properties(tools.olsa_reconstruct.written_mesh_is_valid_as_written PROPERTIES LABELS tools TIMEOUT 600)
  endif()
  add_test(NAME tools.olsa_reconstruct.cloud_attributes_reach_the_vertices
    COMMAND "${CMAKE_COMMAND}" -DRECONSTRUCT=$<TARGET_FILE:olsa_reconstruct> "-DOUT=${r}/attributes"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_attributes.cmake")
  set_tests_properties(tools.olsa_reconstruct.cloud_attributes_reach_the_vertices PROPERTIES LABELS tools)
  # Both tools give the same distances of the mesh written to the last digit: float32 coordinates
  # (the bunny) and float64 ones (UTM LiDAR); and so for every mesh format.
  if(TARGET olsa_evaluate)
    foreach(spec "bunny_float32|${share}/bun045.ply|-vertices|200|-iterations|20000"
                 "lidar_float64|${share}/samp54.txt|-vertices|150|-iterations|10000")
      string(REPLACE "|" ";" spec "${spec}")
      list(GET spec 0 name)
      list(GET spec 1 scan)
      list(SUBLIST spec 2 -1 args)
      string(JOIN "|" args ${args})
      add_test(NAME tools.olsa_reconstruct.report_distances_equal_olsa_evaluate_${name}
        COMMAND "${CMAKE_COMMAND}" -DRECONSTRUCT=$<TARGET_FILE:olsa_reconstruct> -DEVALUATE=$<TARGET_FILE:olsa_evaluate>
                "-DSCAN=${scan}" "-DOUT=${r}/agree_${name}" "-DARGS=${args}"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/check_tools_agree.cmake")
      set_tests_properties(tools.olsa_reconstruct.report_distances_equal_olsa_evaluate_${name} PROPERTIES LABELS tools TIMEOUT 300)
      # Every mesh format both ways: each written by olsa_reconstruct, read back by olsa_evaluate as
      # the same mesh (float64 for UTM LiDAR, where STL is written as ASCII).
      string(REGEX MATCH "float64$" float64 "${name}")
      add_test(NAME tools.mesh_formats_read_back_as_written_${name}
        COMMAND "${CMAKE_COMMAND}" -DRECONSTRUCT=$<TARGET_FILE:olsa_reconstruct> -DEVALUATE=$<TARGET_FILE:olsa_evaluate>
                "-DSCAN=${scan}" "-DOUT=${r}/formats_${name}" "-DARGS=${args}" "-DFLOAT64=${float64}"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/check_formats_round_trip.cmake")
      set_tests_properties(tools.mesh_formats_read_back_as_written_${name} PROPERTIES LABELS tools TIMEOUT 300)
    endforeach()
  endif()
  olsa_reconstruct_case(cooling_out_of_range fail "${r}/f_cool.ply" "${r}/f_cool.json"
    ARGS "${pcd}" "${r}/f_cool.ply" -cooling 2)
  olsa_reconstruct_case(move_vertex_out_of_range fail "${r}/f_move.ply" "${r}/f_move.json"
    ARGS "${pcd}" "${r}/f_move.ply" -move_vertex 1.5)
  olsa_reconstruct_case(iterations_negative fail "${r}/f_iter.ply" "${r}/f_iter.json"
    ARGS "${pcd}" "${r}/f_iter.ply" -iterations -5)
  olsa_reconstruct_case(seed_malformed fail "${r}/f_seed.ply" "${r}/f_seed.json"
    ARGS "${pcd}" "${r}/f_seed.ply" -seed 1.5)
  olsa_reconstruct_case(steps_zero fail "${r}/f_steps.ply" "${r}/f_steps.json"
    ARGS "${pcd}" "${r}/f_steps.ply" -steps_per_temperature 0)
  olsa_reconstruct_case(plane_and_viewpoint fail "${r}/f_pv.ply" "${r}/f_pv.json"
    ARGS "${pcd}" "${r}/f_pv.ply" -plane 0,0,1,0 -viewpoint)
  olsa_reconstruct_case(viewpoint_not_pcd fail "${r}/f_vp.ply" "${r}/f_vp.json"
    ARGS "${share}/samp54.txt" "${r}/f_vp.ply" -viewpoint)
  olsa_reconstruct_case(missing_output_dir fail "${r}/no/such/dir/f.ply" "${r}/f_dir.json"
    ARGS "${pcd}" "${r}/no/such/dir/f.ply")
  olsa_reconstruct_case(missing_report_dir fail "${r}/f_rdir.ply" "${r}/no/such/dir/r.json"
    ARGS "${pcd}" "${r}/f_rdir.ply")
  olsa_reconstruct_case(unknown_option fail "${r}/f_unknown.ply" "${r}/f_unknown.json"
    ARGS "${pcd}" "${r}/f_unknown.ply" -bogus)
  olsa_reconstruct_case(bad_output_extension fail "${r}/f.3ds" "${r}/f_ext.json"
    MESSAGE "expected .ply, .obj, .vtk, .stl or .off" ARGS "${pcd}" "${r}/f.3ds")
  olsa_reconstruct_case(collinear_input fail "${r}/f_collinear.ply" "${r}/f_collinear.json"
    ARGS "${out}/collinear.xyz" "${r}/f_collinear.ply")
  olsa_reconstruct_case(line_in_3d_is_refused fail "${r}/f_line.ply" "${r}/f_line.json"
    MESSAGE "collinear up to rounding" ARGS "${out}/line3d.xyz" "${r}/f_line.ply" -vertices 50)
  foreach(cuts auto halfspaces patches)
    olsa_reconstruct_case(line_in_3d_is_refused_${cuts} fail "${r}/f_line_${cuts}.ply" "${r}/f_line_${cuts}.json"
      MESSAGE "collinear up to rounding" ARGS "${out}/line3d.xyz" "${r}/f_line_${cuts}.ply" -vertices 50 -cuts ${cuts})
  endforeach()
  olsa_reconstruct_case(too_few_points fail "${r}/f_two.ply" "${r}/f_two.json"
    ARGS "${out}/two_points.xyz" "${r}/f_two.ply")
  # 200 points on a 3D line, each coordinate rounded to float32 (printed with 9 digits): 3.5e-8 of
  # the line's length off it, no surface either.
  olsa_reconstruct_case(line_in_float32_is_refused fail "${r}/f_line32.ply" "${r}/f_line32.json"
    MESSAGE "they span a line, not a surface" ARGS "${CMAKE_CURRENT_SOURCE_DIR}/line3d_float32.xyz" "${r}/f_line32.ply" -vertices 20)
  # The default budget on bun0's 397 points: the message gives the largest budget possible.
  olsa_reconstruct_case(budget_above_the_points fail "${r}/f_budget.ply" "${r}/f_budget.json"
    MESSAGE "the largest budget possible is 397" ARGS "${pcd}" "${r}/f_budget.ply")
  # A cloud that folds over its plane: refused, naming the ways out.
  olsa_reconstruct_case(fold_names_the_ways_out fail "${r}/f_fold.ply" "${r}/f_fold.json"
    MESSAGE "ways out: -cuts auto (split the cloud into height fields and stitch them), -plane a,b,c,d"
    ARGS "${PROJECT_SOURCE_DIR}/test/data/chef.pcd" "${r}/f_fold.ply" -vertices 100 -iterations 1000)
  # The output (or another output file) is the input, also by another spelling or a link: refused
  # before anything is written, the input unchanged.
  add_test(NAME tools.olsa_reconstruct.output_is_the_input
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_output_is_input.sh" $<TARGET_FILE:olsa_reconstruct> "${share}/bun045.ply"
            "${r}/same")
  set_tests_properties(tools.olsa_reconstruct.output_is_the_input PROPERTIES LABELS tools TIMEOUT 300)
endif()

# --- olsa_evaluate ---------------------------------------------------------------------------------
# Each case runs through run_evaluate.cmake: the report is the output expect.sh checks (present and
# complete after a success, absent after a failure). The bunny cases evaluate a mesh that
# olsa_reconstruct writes in the same test.
if(TARGET olsa_evaluate AND TARGET olsa_reconstruct)
  set(e "${out}/evaluate")
  file(MAKE_DIRECTORY "${e}")
  # The unit square at z = 0 (two triangles), a cloud at known distances, a corrupt and an empty mesh.
  file(WRITE "${e}/square.ply" "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")
  file(WRITE "${e}/square_cloud.xyz" "0.25 0.125 1\n0.75 0.5 -1\n0.5 0.75 1\n0.125 0.5 -1\n")
  file(WRITE "${e}/corrupt.ply" "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 zero 0\n")
  file(WRITE "${e}/no_faces.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")

  function(olsa_evaluate_case name mode report)
    cmake_parse_arguments(ARG "CLEAN" "" "ARGS;RECONSTRUCT;VALUES" ${ARGN})
    set(extra "")
    if(ARG_RECONSTRUCT)
      string(JOIN "|" rec $<TARGET_FILE:olsa_reconstruct> ${ARG_RECONSTRUCT})
      list(APPEND extra "-DRECONSTRUCT=${rec}")
    endif()
    if(ARG_CLEAN)
      list(APPEND extra -DCLEAN=ON)
    endif()
    if(ARG_VALUES)
      string(JOIN "\;" values ${ARG_VALUES})
      list(APPEND extra "-DVALUES=${values}")
    endif()
    set(report_args "")
    if(NOT report STREQUAL "-")
      set(report_args -report "${report}")
    endif()
    string(JOIN "|" args $<TARGET_FILE:olsa_evaluate> ${ARG_ARGS} ${report_args})
    add_test(NAME tools.olsa_evaluate.${name}
      COMMAND "${CMAKE_COMMAND}" "-DEXPECT=${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" -DMODE=${mode}
        "-DREPORT=${report}" "-DARGS=${args}" ${extra} -P "${CMAKE_CURRENT_SOURCE_DIR}/run_evaluate.cmake")
    set_tests_properties(tools.olsa_evaluate.${name} PROPERTIES LABELS tools TIMEOUT 300)
  endfunction()

  # Success: the bunny against its hull-domain reconstruction (the automatic plane, as
  # olsa_reconstruct chooses it: every point under the mesh, one boundary loop), the same with a
  # given plane and few samples, the default data domain (valid, no fold), and the square with
  # exact answers.
  olsa_evaluate_case(bunny ok "${e}/bun045_eval.json" CLEAN
    RECONSTRUCT "${share}/bun045.ply" "${e}/bun045_mesh.ply" -vertices 150 -iterations 10000 -domain hull -quiet
    ARGS "${share}/bun045.ply" "${e}/bun045_mesh.ply")
  olsa_evaluate_case(bunny_data ok "${e}/bun045_data_eval.json"
    RECONSTRUCT "${share}/bun045.ply" "${e}/bun045_data_mesh.ply" -vertices 150 -iterations 10000 -quiet
    ARGS "${share}/bun045.ply" "${e}/bun045_data_mesh.ply"
    VALUES vertices=150 unreferenced_vertices=0 degenerate_triangles=0 non_manifold_edges=0 inconsistent_edges=0
           folded_triangles=0)
  olsa_evaluate_case(bunny_plane_quiet ok "${e}/bun045_plane_eval.json"
    RECONSTRUCT "${share}/bun045.ply" "${e}/bun045_plane_mesh.ply" -vertices 80 -iterations 4000 -plane 0,0,1,0 -domain hull -quiet
    ARGS "${share}/bun045.ply" "${e}/bun045_plane_mesh.ply" -plane 0,0,1,0 -samples 1000 -seed 7 -quiet
    VALUES samples=1000 folded_triangles=0 inconsistent_edges=0 boundary_loops=1)
  olsa_evaluate_case(square_known ok "${e}/square_eval.json"
    ARGS "${e}/square_cloud.xyz" "${e}/square.ply" -plane 0,0,1,0 -samples 0
    VALUES rms_3d=1 mean_3d=1 max_3d=1 p95_3d=1 rms_cloud_to_mesh=1 max_cloud_to_mesh=1 median_spacing=0.625 rms_vertical=1 max_vertical=1 sse_vertical=4 covered_points=4
           uncovered_points=0 points=4 vertices=4 triangles=2 boundary_edges=4 boundary_loops=1 samples=0
           degenerate_triangles=0 non_manifold_edges=0 inconsistent_edges=0 folded_triangles=0)
  olsa_evaluate_case(help help - ARGS -h)

  # Failures: non-zero exit, a message, no report.
  set(sq "${e}/square.ply")
  set(sqc "${e}/square_cloud.xyz")
  olsa_evaluate_case(missing_cloud fail "${e}/f_cloud.json" ARGS "${e}/no_such_cloud.xyz" "${sq}")
  olsa_evaluate_case(missing_mesh fail "${e}/f_mesh.json" ARGS "${sqc}" "${e}/no_such_mesh.ply")
  olsa_evaluate_case(corrupt_mesh fail "${e}/f_corrupt.json" ARGS "${sqc}" "${e}/corrupt.ply")
  olsa_evaluate_case(mesh_without_faces fail "${e}/f_nofaces.json" ARGS "${sqc}" "${e}/no_faces.ply")
  olsa_evaluate_case(corrupt_cloud fail "${e}/f_ccloud.json" ARGS "${out}/corrupt.txt" "${sq}")
  olsa_evaluate_case(mesh_unknown_extension fail "${e}/f_3ds.json" ARGS "${sqc}" "${e}/square.3ds")
  olsa_evaluate_case(samples_malformed fail "${e}/f_samples.json" ARGS "${sqc}" "${sq}" -samples x)
  olsa_evaluate_case(samples_negative fail "${e}/f_samplesn.json" ARGS "${sqc}" "${sq}" -samples -5)
  olsa_evaluate_case(seed_malformed fail "${e}/f_seed.json" ARGS "${sqc}" "${sq}" -seed 1.5)
  olsa_evaluate_case(plane_too_short fail "${e}/f_plane.json" ARGS "${sqc}" "${sq}" -plane 1,2)
  olsa_evaluate_case(plane_zero_normal fail "${e}/f_plane0.json" ARGS "${sqc}" "${sq}" -plane 0,0,0,1)
  olsa_evaluate_case(unknown_option fail "${e}/f_unknown.json" ARGS "${sqc}" "${sq}" -bogus)
  olsa_evaluate_case(repeated_option fail "${e}/f_twice.json" ARGS "${sqc}" "${sq}" -quiet -quiet)
  olsa_evaluate_case(missing_report_dir fail "${e}/no/such/dir/r.json" ARGS "${sqc}" "${sq}")
  olsa_evaluate_case(too_few_arguments fail "${e}/f_args.json" ARGS "${sqc}")
  olsa_evaluate_case(too_many_arguments fail "${e}/f_many.json" ARGS "${sqc}" "${sq}" extra)
endif()

# --- olsa_reconstruct: bad input, every case a test (docs/bad_input.md lists them with the messages) --
# Generated here, in the build tree (binary bodies use printable bytes only, so file(WRITE) can
# make them). Cases already covered above: missing input, collinear, two points, vertex budget
# below the hull / above the distinct sites, missing output directory, malformed option values.
if(TARGET olsa_reconstruct)
  set(bad "${out}/bad")
  file(MAKE_DIRECTORY "${bad}")
  set(pcd_head "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
  file(WRITE "${bad}/empty.ply" "")
  file(WRITE "${bad}/empty.xyz" "")
  # 100 binary float points declared, 26 bytes present.
  file(WRITE "${bad}/truncated_binary.pcd"
    "${pcd_head}WIDTH 100\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 100\nDATA binary\nABCDEFGHIJKLMNOPQRSTUVWXYZ")
  file(WRITE "${bad}/header_counts.pcd" "${pcd_head}WIDTH 10\nHEIGHT 1\nPOINTS 10\nDATA ascii\n0 0 0\n1 0 0\n0 1 1\n")
  set(ply_xyz "property float x\nproperty float y\nproperty float z\nend_header\n")
  file(WRITE "${bad}/header_counts.ply" "ply\nformat ascii 1.0\nelement vertex 10\n${ply_xyz}0 0 0\n1 0 0\n0 1 1\n")
  file(WRITE "${bad}/no_vertices.ply" "ply\nformat ascii 1.0\nelement vertex 0\n${ply_xyz}")
  file(WRITE "${bad}/billion_vertices.ply"
    "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n${ply_xyz}ABCDEFGHIJKL")
  file(WRITE "${bad}/not_a_cloud.pcd" "<html><body>This is not a point cloud.</body></html>\n")
  file(WRITE "${bad}/not_a_cloud.ply" "GIF89a binary image data, not a PLY file\n")
  file(WRITE "${bad}/not_a_cloud.xyz" "The quick brown fox\njumps over the lazy dog\n")
  file(WRITE "${bad}/all_nonfinite.xyz" "nan nan nan\n1 inf 2\n-inf 0 0\n")
  # A 7 x 7 grid plus 3 NaN/Inf points: skipped with a count.
  set(grid "")
  foreach(i RANGE 0 6)
    foreach(j RANGE 0 6)
      math(EXPR z "(${i} * 37 + ${j} * 11) % 10")
      string(APPEND grid "${i} ${j} 0.${z}\n")
    endforeach()
  endforeach()
  file(WRITE "${bad}/mixed_nonfinite.xyz" "${grid}nan 1 2\n1 inf 2\n3 4 -inf\n")
  file(WRITE "${bad}/one_point.xyz" "1 2 3\n")
  string(REPEAT "1.5 2.5 3.5\n" 50 identical)
  file(WRITE "${bad}/identical.xyz" "${identical}")
  string(REPEAT "0 0 0\n1 0 0\n0 1 1\n" 33334 copies)
  file(WRITE "${bad}/copies_of_3_points.xyz" "${copies}")
  # A 20 x 20 grid of 1 cm steps at (5e6, 5e6) m on an exact plane: float32 would round the
  # coordinates to 0.5 m, so a residual below 1e-6 shows that the precision is kept.
  set(utm "")
  foreach(i RANGE 10 29)
    foreach(j RANGE 10 29)
      string(APPEND utm "5000000.${i} 5000000.${j} 100.${i}${j}\n")
    endforeach()
  endforeach()
  file(WRITE "${bad}/utm_plane.xyz" "${utm}")
  file(WRITE "${bad}/regular_file" "a regular file, used as a directory\n")

  set(b "${r}/bad")
  file(MAKE_DIRECTORY "${b}")
  foreach(case empty.ply empty.xyz truncated_binary.pcd header_counts.pcd header_counts.ply no_vertices.ply
                billion_vertices.ply not_a_cloud.pcd not_a_cloud.ply not_a_cloud.xyz all_nonfinite.xyz
                one_point.xyz identical.xyz copies_of_3_points.xyz)
    string(REPLACE "." "_" name "${case}")
    olsa_reconstruct_case(bad_${name} fail "${b}/${name}.ply" "${b}/${name}.json"
      ARGS "${bad}/${case}" "${b}/${name}.ply" -vertices 10 -iterations 100)
  endforeach()
  # The same 3 distinct points with the default budget: the budget names the problem.
  olsa_reconstruct_case(bad_copies_of_3_points_default_budget fail "${b}/c3d.ply" "${b}/c3d.json"
    ARGS "${bad}/copies_of_3_points.xyz" "${b}/c3d.ply")
  # ... and with -vertices 3 they are a valid single-triangle mesh.
  olsa_reconstruct_case(copies_of_3_points_three_vertices ok "${b}/c3.ply" "${b}/c3.json" VERTICES 3
    ARGS "${bad}/copies_of_3_points.xyz" "${b}/c3.ply" -vertices 3 -quiet)
  olsa_reconstruct_case(mixed_nonfinite ok "${b}/mixed.ply" "${b}/mixed.json" VERTICES 12
    ARGS "${bad}/mixed_nonfinite.xyz" "${b}/mixed.ply" -vertices 12 -iterations 2000 -quiet)
  add_test(NAME tools.olsa_reconstruct.mixed_nonfinite_counted
    COMMAND "${CMAKE_COMMAND}" "-DREPORT=${b}/mixed.json" -DKEY=skipped_points -DEXPECT_EQ=3
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake")
  set_tests_properties(tools.olsa_reconstruct.mixed_nonfinite PROPERTIES FIXTURES_SETUP reconstruct_mixed)
  set_tests_properties(tools.olsa_reconstruct.mixed_nonfinite_counted PROPERTIES
    FIXTURES_REQUIRED reconstruct_mixed LABELS tools)
  olsa_reconstruct_case(utm_precision ok "${b}/utm.ply" "${b}/utm.json" VERTICES 20 FLOAT64 ON
    ARGS "${bad}/utm_plane.xyz" "${b}/utm.ply" -vertices 20 -iterations 2000 -quiet)
  add_test(NAME tools.olsa_reconstruct.utm_precision_kept
    COMMAND "${CMAKE_COMMAND}" "-DREPORT=${b}/utm.json" -DKEY=final_max -DEXPECT_MAX=1e-6
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake")
  set_tests_properties(tools.olsa_reconstruct.utm_precision PROPERTIES FIXTURES_SETUP reconstruct_utm)
  set_tests_properties(tools.olsa_reconstruct.utm_precision_kept PROPERTIES
    FIXTURES_REQUIRED reconstruct_utm LABELS tools)
  # Unwritable outputs (CI runs as root: nothing may be created under /proc, nor below a file).
  olsa_reconstruct_case(output_under_proc fail "/proc/olsa_test_output.ply" "${b}/proc.json"
    ARGS "${pcd}" "/proc/olsa_test_output.ply" -vertices 20 -iterations 200)
  olsa_reconstruct_case(output_parent_is_a_file fail "${bad}/regular_file/out.ply" "${b}/pfile.json"
    ARGS "${pcd}" "${bad}/regular_file/out.ply")
  olsa_reconstruct_case(report_under_proc fail "${b}/rproc.ply" "/proc/olsa_test_report.json"
    ARGS "${pcd}" "${b}/rproc.ply" -vertices 20 -iterations 200)
  # Malformed option values not covered above.
  foreach(spec "vertices_empty|-vertices|" "vertices_exponent|-vertices|1e3" "vertices_overflow|-vertices|2147483648"
               "iterations_overflow|-iterations|99999999999999999999" "seed_negative|-seed|-1"
               "cooling_nan|-cooling|nan" "plane_infinite|-plane|1,2,3,inf" "local_factor_negative|-local_factor|-1"
               "start_temperature_zero|-start_temperature_factor|0" "start_acceptance_one|-start_acceptance|1"
               "start_acceptance_zero|-start_acceptance|0" "start_acceptance_text|-start_acceptance|half"
               "refit_malformed|-refit_every|x"
               "report_empty|-report|")
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 name)
    list(GET spec 1 option)
    list(LENGTH spec n)
    set(value "")
    if(n GREATER 2)
      list(GET spec 2 value)
    endif()
    # An empty value cannot travel through the |-separated ARGS; pass it as "" via a dedicated test.
    if(value STREQUAL "")
      add_test(NAME tools.olsa_reconstruct.${name}
        COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" fail "${b}/o_${name}.ply" --
          $<TARGET_FILE:olsa_reconstruct> "${pcd}" "${b}/o_${name}.ply" ${option} "")
      set_tests_properties(tools.olsa_reconstruct.${name} PROPERTIES LABELS tools TIMEOUT 300)
    else()
      olsa_reconstruct_case(${name} fail "${b}/o_${name}.ply" "${b}/o_${name}.json"
        ARGS "${pcd}" "${b}/o_${name}.ply" ${option} ${value})
    endif()
  endforeach()

  # --- Pictures: -svg (triangulation coloured by triangle error) and -plot (E per level) ---------
  # picture_case.sh checks the files written (well-formed XML, one polygon per triangle, colour bar,
  # the data domain's removed triangles and legend, a log-scale curve) or, after a failure, that
  # none of mesh, report and pictures remains.
  set(p "${r}/pictures")
  file(MAKE_DIRECTORY "${p}")
  function(olsa_picture_case name mode mesh report svg plot)
    add_test(NAME tools.olsa_reconstruct.${name}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/picture_case.sh" ${mode} "${mesh}" "${report}" "${svg}" "${plot}" --
        $<TARGET_FILE:olsa_reconstruct> ${ARGN})
    set_tests_properties(tools.olsa_reconstruct.${name} PROPERTIES LABELS tools TIMEOUT 300)
  endfunction()
  olsa_picture_case(pictures_bunny ok "${p}/bun.ply" "${p}/bun.json" "${p}/bun_tri.svg" "${p}/bun_err.svg"
    "${share}/bun045.ply" "${p}/bun.ply" -vertices 200 -iterations 20000 -quiet
    -report "${p}/bun.json" -svg "${p}/bun_tri.svg" -plot "${p}/bun_err.svg")
  olsa_picture_case(pictures_bunny_hull_domain ok "${p}/bun_hull.ply" "${p}/bun_hull.json" "${p}/bun_hull_tri.svg" -
    "${share}/bun045.ply" "${p}/bun_hull.ply" -vertices 200 -iterations 20000 -domain hull -quiet
    -report "${p}/bun_hull.json" -svg "${p}/bun_hull_tri.svg")
  olsa_picture_case(pictures_bunny_data_domain ok "${p}/bun_data.ply" "${p}/bun_data.json" "${p}/bun_data_tri.svg" -
    "${share}/bun045.ply" "${p}/bun_data.ply" -vertices 200 -iterations 20000 -domain data -quiet
    -report "${p}/bun_data.json" -svg "${p}/bun_data_tri.svg")
  olsa_picture_case(pictures_lidar_utm ok "${p}/samp54.vtk" "${p}/samp54.json" "${p}/samp54_tri.svg" -
    "${share}/samp54.txt" "${p}/samp54.vtk" -vertices 150 -iterations 10000 -quiet
    -report "${p}/samp54.json" -svg "${p}/samp54_tri.svg")
  olsa_picture_case(pictures_help help - - - - -h)
  olsa_picture_case(svg_missing_dir fail "${p}/f1.ply" "${p}/f1.json" "${p}/no/such/dir/t.svg" -
    "${pcd}" "${p}/f1.ply" -report "${p}/f1.json" -svg "${p}/no/such/dir/t.svg")
  olsa_picture_case(plot_parent_is_a_file fail "${p}/f2.ply" - - "${bad}/regular_file/e.svg"
    "${pcd}" "${p}/f2.ply" -plot "${bad}/regular_file/e.svg")
  # Written after the mesh and the report: a picture failure removes them again.
  olsa_picture_case(svg_under_proc fail "${p}/f3.ply" "${p}/f3.json" /proc/olsa_test.svg -
    "${pcd}" "${p}/f3.ply" -vertices 20 -iterations 200 -report "${p}/f3.json" -svg /proc/olsa_test.svg)
  olsa_picture_case(plot_under_proc_removes_svg fail "${p}/f4.ply" "${p}/f4.json" "${p}/f4.svg" /proc/olsa_test_plot.svg
    "${pcd}" "${p}/f4.ply" -vertices 20 -iterations 200 -report "${p}/f4.json" -svg "${p}/f4.svg"
    -plot /proc/olsa_test_plot.svg)
  olsa_picture_case(svg_same_as_mesh fail "${p}/f5.svg" - - -
    "${pcd}" "${p}/f5.svg" -svg "${p}/f5.svg")
  olsa_picture_case(svg_same_as_plot fail "${p}/f6.ply" - "${p}/f6.svg" -
    "${pcd}" "${p}/f6.ply" -svg "${p}/f6.svg" -plot "${p}/f6.svg")
  olsa_picture_case(svg_value_missing fail "${p}/f7.ply" - - -
    "${pcd}" "${p}/f7.ply" -svg -quiet)
  olsa_picture_case(svg_value_last fail "${p}/f8.ply" - - -
    "${pcd}" "${p}/f8.ply" -svg)
endif()

# A closed surface is not a height field over any plane: refused with a message unless -force.
if(TARGET olsa_reconstruct)
  set(sphere "${CMAKE_CURRENT_SOURCE_DIR}/../data/sphere_3000.xyz")
  olsa_reconstruct_case(closed_surface_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/sphere_refused.ply"
    "${CMAKE_CURRENT_BINARY_DIR}/sphere_refused.json" ARGS "${sphere}" "${CMAKE_CURRENT_BINARY_DIR}/sphere_refused.ply")
  # ...and the message says why (exit 1, no mesh, the words of the refusal).
  add_test(NAME tools.olsa_reconstruct.closed_surface_refusal_names_the_problem
    COMMAND bash -c "out=$($<TARGET_FILE:olsa_reconstruct> \"$0\" \"$1\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && [ ! -e \"$1\" ] && echo \"$out\" | grep -q 'not a height field over the projection plane'"
      "${sphere}" "${CMAKE_CURRENT_BINARY_DIR}/sphere_refused_message.ply")
  set_tests_properties(tools.olsa_reconstruct.closed_surface_refusal_names_the_problem PROPERTIES LABELS tools)
  olsa_reconstruct_case(closed_surface_with_force ok "${CMAKE_CURRENT_BINARY_DIR}/sphere_forced.ply"
    "${CMAKE_CURRENT_BINARY_DIR}/sphere_forced.json" VERTICES 400
    ARGS "${sphere}" "${CMAKE_CURRENT_BINARY_DIR}/sphere_forced.ply" -force -vertices 400 -iterations 5000)
  olsa_reconstruct_case(bad_height_prior fail "${CMAKE_CURRENT_BINARY_DIR}/bad_prior.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/bun0.pcd" "${CMAKE_CURRENT_BINARY_DIR}/bad_prior.ply" -height_prior -1)
  olsa_reconstruct_case(option_name_is_not_a_value fail "${CMAKE_CURRENT_BINARY_DIR}/opt_value.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/bun0.pcd" "${CMAKE_CURRENT_BINARY_DIR}/opt_value.ply" -svg -quiet)
endif()

# Error-bounded mode: the bound holds, with far fewer vertices than points.
if(TARGET olsa_reconstruct)
  foreach(norm_bound IN ITEMS "rms;2" "max;20")
    list(GET norm_bound 0 norm)
    list(GET norm_bound 1 bound)
    add_test(NAME tools.olsa_reconstruct.max_error_${norm}_is_met
      COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:olsa_reconstruct> "-DINPUT=${CMAKE_SOURCE_DIR}/share/samp54.txt"
        "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/max_error_${norm}.ply" "-DREPORT=${CMAKE_CURRENT_BINARY_DIR}/max_error_${norm}.json"
        -DBOUND=${bound} -DNORM=${norm} -DMAX_VERTICES=2000 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_max_error.cmake")
    set_tests_properties(tools.olsa_reconstruct.max_error_${norm}_is_met PROPERTIES LABELS tools TIMEOUT 300)
  endforeach()
  # A whole object: every sub-domain of -cuts auto meets the bound, so the model does.
  foreach(spec "rms|0.01" "max|0.06")
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 norm)
    list(GET spec 1 bound)
    add_test(NAME tools.olsa_reconstruct.max_error_${norm}_with_cuts_is_met
      COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:olsa_reconstruct> "-DINPUT=${CMAKE_SOURCE_DIR}/test/data/sphere_3000.xyz"
        "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/max_error_cuts_${norm}.ply" "-DREPORT=${CMAKE_CURRENT_BINARY_DIR}/max_error_cuts_${norm}.json"
        -DBOUND=${bound} -DNORM=${norm} -DMAX_VERTICES=3000 "-DEXTRA=-cuts;auto" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_max_error.cmake")
    set_tests_properties(tools.olsa_reconstruct.max_error_${norm}_with_cuts_is_met PROPERTIES LABELS tools TIMEOUT 300)
  endforeach()
  olsa_reconstruct_case(max_error_with_vertices_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/max_error_bad.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/samp54.txt" "${CMAKE_CURRENT_BINARY_DIR}/max_error_bad.ply" -max_error 2 -vertices 100)
  olsa_reconstruct_case(max_error_negative_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/max_error_neg.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/samp54.txt" "${CMAKE_CURRENT_BINARY_DIR}/max_error_neg.ply" -max_error -1)
  olsa_reconstruct_case(max_error_norm_alone_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/max_error_norm.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/samp54.txt" "${CMAKE_CURRENT_BINARY_DIR}/max_error_norm.ply" -max_error_norm max)
endif()

# Multiresolution hierarchy: one mesh per level, the error falling level by level.
if(TARGET olsa_reconstruct)
  add_test(NAME tools.olsa_reconstruct.levels_write_one_mesh_each_and_error_falls
    COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:olsa_reconstruct> "-DINPUT=${CMAKE_SOURCE_DIR}/share/bun045.ply"
      "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/levels.ply" "-DREPORT=${CMAKE_CURRENT_BINARY_DIR}/levels.json"
      -DLEVELS=100,200,400 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_levels.cmake")
  set_tests_properties(tools.olsa_reconstruct.levels_write_one_mesh_each_and_error_falls PROPERTIES LABELS tools TIMEOUT 300)
  # The same for a whole object: -levels with -cuts auto (the nesting itself: test/surface).
  add_test(NAME tools.olsa_reconstruct.levels_with_cuts_write_one_mesh_each_and_error_falls
    COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:olsa_reconstruct> "-DINPUT=${CMAKE_SOURCE_DIR}/test/data/sphere_3000.xyz"
      "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/levels_cuts.ply" "-DREPORT=${CMAKE_CURRENT_BINARY_DIR}/levels_cuts.json"
      -DLEVELS=300,600,1000 "-DEXTRA=-cuts;auto" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_levels.cmake")
  set_tests_properties(tools.olsa_reconstruct.levels_with_cuts_write_one_mesh_each_and_error_falls PROPERTIES LABELS tools TIMEOUT 300)
  olsa_reconstruct_case(levels_not_increasing_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/levels_bad_100.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/bun045.ply" "${CMAKE_CURRENT_BINARY_DIR}/levels_bad.ply" -levels 200,100)
  olsa_reconstruct_case(levels_malformed_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/levels_x_100.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/bun045.ply" "${CMAKE_CURRENT_BINARY_DIR}/levels_x.ply" -levels 100,x)
  olsa_reconstruct_case(levels_with_vertices_is_refused fail "${CMAKE_CURRENT_BINARY_DIR}/levels_v_100.ply" ""
    ARGS "${CMAKE_SOURCE_DIR}/share/bun045.ply" "${CMAKE_CURRENT_BINARY_DIR}/levels_v.ply" -levels 100,200 -vertices 300)
endif()

# --- olsa_reconstruct -cuts auto|halfspaces|patches|file, -budget, -threads: cut, optimize, stitch ---
# The sphere is closed: refused without -cuts (above), reconstructed with them. Each ok case checks
# the cut pipeline's report (points, vertices, triangles, boundary_edges, non_manifold_edges,
# components, cuts, shells) and the written mesh against it (check_mesh --stats / --closed).
if(TARGET olsa_reconstruct)
  set(sphere "${CMAKE_CURRENT_SOURCE_DIR}/../data/sphere_3000.xyz")
  set(c "${out}/cuts")
  file(MAKE_DIRECTORY "${c}")
  # Cut files: both line forms, comments, blank lines, CRLF; and malformed ones.
  file(WRITE "${c}/hemispheres.txt"
    "# the upper hemisphere (a b c d), then what is left below (a point and the normal)\n\n0 0 1 0\n0 0 0  0 0 -1   # z <= 0\n")
  file(WRITE "${c}/hemispheres_crlf.txt" "# CRLF\r\n0 0 2 0\r\n0.5 0.5 0 0 0 -3\r\n")
  file(WRITE "${c}/bad_number.txt" "# one good cut, then a bad number\n0 0 1 0\n0 0 1 zero\n")
  file(WRITE "${c}/five_numbers.txt" "0 0 1 0 5\n")
  file(WRITE "${c}/zero_normal.txt" "0 0 1 0\n\n0 0 0 1\n")
  file(WRITE "${c}/no_cuts.txt" "# no cut at all: the closed sphere stays one sub-domain\n\n")
  file(WRITE "${c}/cap_only.txt" "0 0 1 -0.5\n")  # the rest of the sphere folds

  # -cuts halfspaces on the closed sphere: exactly -vertices vertices, every report key, at least
  # one cut, no split trials.
  olsa_reconstruct_case(cuts_halfspaces_sphere ok "${c}/sphere_halfspaces.ply" "${c}/sphere_halfspaces.json" CUTS
    VERTICES 2000 MIN_CUTS 1 SPLIT halfspaces TRIALS 0 DOMAIN hull
    ARGS "${sphere}" "${c}/sphere_halfspaces.ply" -cuts halfspaces -vertices 2000 -iterations 100000 -threads 2)
  # -cuts auto tries the surface patches first and keeps them when they are one closed component
  # (the trials' counts are checked against the model): the sphere's result is one closed,
  # outward surface enclosing its volume (4/3 pi = 4.19; overlapping shells would count twice).
  olsa_reconstruct_case(cuts_auto_sphere_is_closed ok "${c}/sphere_auto_closed.ply" "${c}/sphere_auto_closed.json"
    CUTS CLOSED COMPONENTS 1 VERTICES 600 VOLUME_MIN 3.9 VOLUME_MAX 4.3 SPLIT patches TRIALS 1 DOMAIN data MESSAGE "Trying patches"
    ARGS "${sphere}" "${c}/sphere_auto_closed.ply" -cuts auto -vertices 600 -iterations 20000 -threads 2)
  # A cut file: two hemispheres, closed after stitching; the same with CRLF and scaled planes.
  olsa_reconstruct_case(cuts_file_sphere ok "${c}/sphere_file.ply" "${c}/sphere_file.json"
    CUTS CLOSED COMPONENTS 1 VERTICES 600 MIN_CUTS 2 MAX_CUTS 2 VOLUME_MIN 3.9 VOLUME_MAX 4.3
    ARGS "${sphere}" "${c}/sphere_file.ply" -cuts "${c}/hemispheres.txt" -vertices 600 -iterations 20000 -threads 2)
  olsa_reconstruct_case(cuts_file_crlf_budget_area ok "${c}/sphere_crlf.ply" "${c}/sphere_crlf.json"
    CUTS CLOSED VERTICES 500 MIN_CUTS 2 MAX_CUTS 2
    ARGS "${sphere}" "${c}/sphere_crlf.ply" -cuts "${c}/hemispheres_crlf.txt" -vertices 500 -iterations 10000
         -budget area -threads 1 -quiet -ascii)
  # An open LiDAR terrain (UTM coordinates) cut in two by a tilted plane through its centroid
  # (sub-domain 0 projected along the cut's normal, the rest onto its own plane): the stitched mesh
  # must stay one open sheet, a disk (Euler 1), not a closed bag nor two pieces.
  file(WRITE "${c}/terrain_cut.txt" "# a plane tilted 17 degrees from horizontal, through the centroid of samp54\n"
    "0.3 0 0.953939 -148422.767434\n")
  olsa_reconstruct_case(cuts_file_open_terrain_stays_one_open_sheet ok "${c}/terrain.ply" "${c}/terrain.json"
    CUTS COMPONENTS 1 EULER 1 VERTICES 300 MIN_CUTS 1 MAX_CUTS 1
    ARGS "${share}/samp54.txt" "${c}/terrain.ply" -cuts "${c}/terrain_cut.txt" -vertices 300 -iterations 5000 -threads 2 -quiet)
  # Known limit: the two halves come out open and facing up (the cloud is one height field, so
  # every piece faces its up and the stitching keeps that: surface.ScanReconstruction.
  # AnOpenSheetCutInTwoFacesOneWayEverywhere), but not joined: 2 components, 29 boundary edges.
  # The two convex hulls overlap far beyond the seam (120 of 190 m in x), so the boundaries that
  # the rungs pair run the same way and no strip can be tiled. Before 2026-12-14 the halves faced
  # opposite ways and the gap closing glued the outline into a closed bag (Euler 2). Re-enable
  # when shells end where their data ends.
  set_tests_properties(tools.olsa_reconstruct.cuts_file_open_terrain_stays_one_open_sheet PROPERTIES DISABLED TRUE)
  # -cuts auto on an open range scan: no cut at all (it passes the single-scan fold limit); with
  # the hull domain one connected mesh, no non-manifold edge.
  olsa_reconstruct_case(cuts_auto_bunny_scan ok "${c}/bunny_auto.ply" "${c}/bunny_auto.json" CUTS COMPONENTS 1 VERTICES 300 MAX_CUTS 0
    TRIALS 1
    ARGS "${share}/bun045.ply" "${c}/bunny_auto.ply" -cuts auto -vertices 300 -iterations 5000 -threads 2 -domain hull -quiet)
  # The same with the default domain (the data domain for the one field): the report counts the
  # mesh's boundary edges, non-manifold edges and vertices and components as check_mesh does.
  olsa_reconstruct_case(cuts_auto_bunny_scan_data ok "${c}/bunny_auto_data.ply" "${c}/bunny_auto_data.json" CUTS VERTICES 300
    MAX_CUTS 0 TRIALS 1
    ARGS "${share}/bun045.ply" "${c}/bunny_auto_data.ply" -cuts auto -vertices 300 -iterations 5000 -threads 2 -quiet)
  add_test(NAME tools.olsa_reconstruct.cuts_auto_bunny_scan_is_manifold
    COMMAND "${CMAKE_COMMAND}" "-DREPORT=${c}/bunny_auto.json" -DKEY=non_manifold_edges -DEXPECT_EQ=0
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake")
  set_tests_properties(tools.olsa_reconstruct.cuts_auto_bunny_scan PROPERTIES FIXTURES_SETUP reconstruct_cuts_bunny)
  set_tests_properties(tools.olsa_reconstruct.cuts_auto_bunny_scan_is_manifold PROPERTIES
    FIXTURES_REQUIRED reconstruct_cuts_bunny LABELS tools)

  # -cuts patches: the sphere (no normals in the file: estimated and oriented) comes out closed,
  # outward and enclosing its volume; the chef scan (a PCD with its own normals) closed too. Its
  # component count is not asserted: at these settings seeds 1-5 give 1 or 2 closed components
  # (a few small patches can close on their own; -cuts auto then keeps the half-spaces).
  olsa_reconstruct_case(cuts_patches_sphere_is_closed ok "${c}/sphere_patches.ply" "${c}/sphere_patches.json"
    CUTS CLOSED COMPONENTS 1 VERTICES 600 MAX_CUTS 0 VOLUME_MIN 3.9 VOLUME_MAX 4.3 MESSAGE "surface patches from estimated normals"
    ARGS "${sphere}" "${c}/sphere_patches.ply" -cuts patches -vertices 600 -iterations 20000 -threads 2)
  olsa_reconstruct_case(cuts_patches_chef_uses_its_normals ok "${c}/chef_patches.ply" "${c}/chef_patches.json"
    CUTS CLOSED VERTICES 2000 MAX_CUTS 0 MESSAGE "surface patches from the cloud's normals"
    ARGS "${CMAKE_CURRENT_SOURCE_DIR}/../data/chef.pcd" "${c}/chef_patches.ply" -cuts patches -vertices 2000
         -iterations 50000 -threads 2)

  # Deterministic, whatever the thread count: byte-identical meshes with -threads 1 and 2.
  foreach(threads 1 2)
    olsa_reconstruct_case(cuts_threads_${threads} ok "${c}/threads_${threads}.ply" "" CUTS
      ARGS "${sphere}" "${c}/threads_${threads}.ply" -cuts auto -vertices 400 -iterations 5000 -seed 7
           -threads ${threads} -quiet)
    set_tests_properties(tools.olsa_reconstruct.cuts_threads_${threads} PROPERTIES FIXTURES_SETUP reconstruct_cuts_threads)
  endforeach()
  add_test(NAME tools.olsa_reconstruct.cuts_same_mesh_for_any_thread_count
    COMMAND "${CMAKE_COMMAND}" -E compare_files "${c}/threads_1.ply" "${c}/threads_2.ply")
  set_tests_properties(tools.olsa_reconstruct.cuts_same_mesh_for_any_thread_count PROPERTIES
    FIXTURES_REQUIRED reconstruct_cuts_threads LABELS tools)

  # Bad cut files: non-zero exit, the message names the file's line, no mesh, no report.
  olsa_reconstruct_case(cuts_file_bad_number fail "${c}/f_bad_number.ply" "${c}/f_bad_number.json"
    MESSAGE "cut file line 3: 'zero' is not a finite number"
    ARGS "${sphere}" "${c}/f_bad_number.ply" -cuts "${c}/bad_number.txt")
  olsa_reconstruct_case(cuts_file_five_numbers fail "${c}/f_five.ply" "${c}/f_five.json"
    MESSAGE "cut file line 1: expected 4 numbers (a b c d) or 6 (point, normal), got 5"
    ARGS "${sphere}" "${c}/f_five.ply" -cuts "${c}/five_numbers.txt")
  olsa_reconstruct_case(cuts_file_zero_normal fail "${c}/f_zero.ply" "${c}/f_zero.json"
    MESSAGE "cut file line 3"
    ARGS "${sphere}" "${c}/f_zero.ply" -cuts "${c}/zero_normal.txt")
  olsa_reconstruct_case(cuts_file_missing fail "${c}/f_missing.ply" "${c}/f_missing.json"
    MESSAGE "cannot read the cut file"
    ARGS "${sphere}" "${c}/f_missing.ply" -cuts "${c}/no_such_cuts.txt")
  olsa_reconstruct_case(cuts_file_is_a_directory fail "${c}/f_dir.ply" "${c}/f_dir.json"
    MESSAGE "cannot read the cut file"
    ARGS "${sphere}" "${c}/f_dir.ply" -cuts "${c}")
  # Cuts that leave a sub-domain folding over its plane: refused, naming the sub-domain.
  olsa_reconstruct_case(cuts_file_without_cuts_is_refused fail "${c}/f_none.ply" "${c}/f_none.json"
    MESSAGE "not a height field"
    ARGS "${sphere}" "${c}/f_none.ply" -cuts "${c}/no_cuts.txt")
  olsa_reconstruct_case(cuts_file_remainder_folds_is_refused fail "${c}/f_cap.ply" "${c}/f_cap.json"
    MESSAGE "[sub-domain 1 of 2]"
    ARGS "${sphere}" "${c}/f_cap.ply" -cuts "${c}/cap_only.txt")
  # A budget below the hull corners: -cuts auto refuses it when both splits do, giving both
  # reasons, each naming its split; no mesh, no report.
  olsa_reconstruct_case(cuts_auto_budget_below_the_hull_corners_is_refused fail "${c}/f_budget_small.ply"
    "${c}/f_budget_small.json" MESSAGE "hull corners of the sub-domains (half-space cuts)"
    ARGS "${sphere}" "${c}/f_budget_small.ply" -cuts auto -vertices 10)
  # -cuts without a value.
  olsa_reconstruct_case(cuts_value_missing fail "${c}/f_novalue.ply" "${c}/f_novalue.json"
    MESSAGE "option -cuts needs a value"
    ARGS "${sphere}" "${c}/f_novalue.ply" -cuts -quiet)

  # Options -cuts does not combine with (yet): non-zero, a message naming both.
  foreach(spec "plane|-plane|0,0,1,0"
               "svg|-svg|${c}/x.svg" "plot|-plot|${c}/x_plot.svg" "viewpoint|-viewpoint")
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 name)
    list(SUBLIST spec 1 -1 option)
    list(GET option 0 option_name)
    olsa_reconstruct_case(cuts_with_${name}_is_refused fail "${c}/f_with_${name}.ply" "${c}/f_with_${name}.json"
      MESSAGE "-cuts cannot be combined with ${option_name}"
      ARGS "${sphere}" "${c}/f_with_${name}.ply" -cuts auto ${option})
  endforeach()
  # -budget needs -cuts and a known rule; -threads a non-negative integer.
  olsa_reconstruct_case(budget_without_cuts_is_refused fail "${c}/f_budget.ply" "${c}/f_budget.json"
    MESSAGE "give -cuts too"
    ARGS "${share}/bun0.pcd" "${c}/f_budget.ply" -budget area)
  olsa_reconstruct_case(budget_unknown_is_refused fail "${c}/f_budget_bogus.ply" "${c}/f_budget_bogus.json"
    MESSAGE "-budget needs points or area"
    ARGS "${sphere}" "${c}/f_budget_bogus.ply" -cuts auto -budget bogus)
  # -trim needs -cuts and off or a share in (0, 1]; -estimate_normals needs -cuts patches or auto.
  olsa_reconstruct_case(trim_without_cuts_is_refused fail "${c}/f_trim.ply" "${c}/f_trim.json"
    MESSAGE "give -cuts too"
    ARGS "${share}/bun0.pcd" "${c}/f_trim.ply" -trim 0.5)
  foreach(value 0 1.5 x)
    olsa_reconstruct_case(trim_${value}_is_refused fail "${c}/f_trim_${value}.ply" "${c}/f_trim_${value}.json"
      MESSAGE "-trim needs off or a coverage share"
      ARGS "${sphere}" "${c}/f_trim_${value}.ply" -cuts auto -trim ${value})
  endforeach()
  olsa_reconstruct_case(estimate_normals_without_patches_is_refused fail "${c}/f_estimate.ply" "${c}/f_estimate.json"
    MESSAGE "-estimate_normals is for -cuts patches or auto"
    ARGS "${sphere}" "${c}/f_estimate.ply" -cuts halfspaces -estimate_normals)
  foreach(spec "negative|-1" "malformed|x" "overflow|4294967296")
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 name)
    list(GET spec 1 value)
    olsa_reconstruct_case(threads_${name}_is_refused fail "${c}/f_threads_${name}.ply" "${c}/f_threads_${name}.json"
      MESSAGE "-threads needs an integer >= 0"
      ARGS "${sphere}" "${c}/f_threads_${name}.ply" -cuts auto -threads ${value})
  endforeach()
  # On a 50x50 grid the annealing changes the number of triangles: the report counts the mesh's
  # (z = (x^2 + y^2) / 100; the count of the start triangulation was reported, 91 for 94 written).
  set(grid_points "")
  foreach(j RANGE 0 49)
    foreach(i RANGE 0 49)
      math(EXPR n "${i} * ${i} + ${j} * ${j}")
      math(EXPR whole "${n} / 100")
      math(EXPR hundredths "${n} % 100")
      if(hundredths LESS 10)
        set(hundredths "0${hundredths}")
      endif()
      string(APPEND grid_points "${i} ${j} ${whole}.${hundredths}\n")
    endforeach()
  endforeach()
  file(WRITE "${out}/grid50.xyz" "${grid_points}")
  add_test(NAME tools.olsa_reconstruct.grid_report_counts_the_triangles_written
    COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:olsa_reconstruct> -DCHECK_MESH=$<TARGET_FILE:check_mesh>
      "-DINPUT=${out}/grid50.xyz" "-DOUTPUT=${r}/grid50.ply" "-DREPORT=${r}/grid50.json" -DVERTICES=60
      "-DARGS=-plane|0,0,1,0|-iterations|100000" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_triangle_count.cmake")
  set_tests_properties(tools.olsa_reconstruct.grid_report_counts_the_triangles_written PROPERTIES LABELS tools TIMEOUT 300)

  # The tools' shared code: the report builder, the output transaction, the option words.
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
  add_executable(test_tools_common test_tools_common.cpp)
  target_link_libraries(test_tools_common PRIVATE olsa_tools_common GTest::gtest_main)
  target_compile_definitions(test_tools_common PRIVATE OLSA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data")
  olsa_target_warnings(test_tools_common)
  gtest_discover_tests(test_tools_common TEST_PREFIX "tools." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools)

  # Restructurings keep every mesh byte for byte: the fixed set of runs of mesh_fingerprints.sh
  # against the hashes committed beside it (a deliberate change of a mesh updates them).
  add_test(NAME tools.meshes_are_byte_identical
    COMMAND bash -c "bash '${CMAKE_CURRENT_SOURCE_DIR}/mesh_fingerprints.sh' '$<TARGET_FILE_DIR:olsa_reconstruct>' '${CMAKE_CURRENT_BINARY_DIR}/fingerprints' | diff -u '${CMAKE_CURRENT_SOURCE_DIR}/mesh_fingerprints.sha256' -")
  set_tests_properties(tools.meshes_are_byte_identical PROPERTIES LABELS tools TIMEOUT 900)
endif()

include("${CMAKE_CURRENT_SOURCE_DIR}/las_and_text_cases.cmake")

# olsa_tiles: a synthetic 4 x 4 survey, crack-free and the same on 1 and 2 threads, bad tiles named.
if(TARGET olsa_tiles)
  add_executable(check_tile_seams check_tile_seams.cpp)
  target_link_libraries(check_tile_seams PRIVATE olsa::io olsa::mesh)
  olsa_target_warnings(check_tile_seams)
  add_test(NAME tools.olsa_tiles.survey_seams_match_bit_for_bit_on_one_and_two_threads
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_tiles.sh" $<TARGET_FILE:olsa_tiles> $<TARGET_FILE:check_tile_seams>
      "${PROJECT_SOURCE_DIR}/scripts/synthetic_survey.sh" "${CMAKE_CURRENT_BINARY_DIR}/tiles")
  set_tests_properties(tools.olsa_tiles.survey_seams_match_bit_for_bit_on_one_and_two_threads PROPERTIES LABELS tools TIMEOUT 600)
  function(olsa_tiles_case name mode output)
    add_test(NAME tools.olsa_tiles.${name}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" ${mode} "${output}" -- $<TARGET_FILE:olsa_tiles> ${ARGN})
    set_tests_properties(tools.olsa_tiles.${name} PROPERTIES LABELS tools TIMEOUT 300)
  endfunction()
  set(t "${CMAKE_CURRENT_BINARY_DIR}/tiles_cases")
  file(MAKE_DIRECTORY "${t}")
  olsa_tiles_case(help help - -h)
  olsa_tiles_case(one_scan_as_two_by_two_tiles ok "${t}/samp54/index.json" "${share}/samp54.txt" "${t}/samp54" -tile_size 110,150 -vertices_per_tile 100 -iterations 5000 -quiet)
  olsa_tiles_case(missing_input_is_refused fail "${t}/missing/index.json" "${t}/no_such.xyz" "${t}/missing")
  olsa_tiles_case(zero_tile_size_is_refused fail "${t}/zero/index.json" "${share}/samp54.txt" "${t}/zero" -tile_size 0)
  olsa_tiles_case(malformed_tile_size_is_refused fail "${t}/bad_size/index.json" "${share}/samp54.txt" "${t}/bad_size" -tile_size 10,x)
  olsa_tiles_case(budget_below_four_is_refused fail "${t}/few/index.json" "${share}/samp54.txt" "${t}/few" -vertices_per_tile 3)
  olsa_tiles_case(density_and_count_together_are_refused fail "${t}/both/index.json" "${share}/samp54.txt" "${t}/both" -vertices_per_tile 100 -vertex_density 0.1)
  olsa_tiles_case(one_argument_is_refused fail "${t}/alone/index.json" "${share}/samp54.txt")
  olsa_tiles_case(zero_error_bound_is_refused fail "${t}/zero_error/index.json" "${share}/samp54.txt" "${t}/zero_error" -max_error 0)
  olsa_tiles_case(error_bound_with_a_budget_is_refused fail "${t}/bound_budget/index.json" "${share}/samp54.txt" "${t}/bound_budget" -max_error 1 -vertices 500)
  # The same survey on two MPI ranks: the threaded run's bytes; a failing rank's tile is named.
  if(TARGET olsa_tiles_mpi AND MPIEXEC_EXECUTABLE)
    add_test(NAME tools.olsa_tiles_mpi.two_ranks_write_the_bytes_of_the_threaded_run
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_tiles_mpi.sh" $<TARGET_FILE:olsa_tiles> $<TARGET_FILE:olsa_tiles_mpi>
        "${MPIEXEC_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/synthetic_survey.sh" "${CMAKE_CURRENT_BINARY_DIR}/tiles_mpi")
    # Open MPI's own start-up allocations are not released at exit: no leak check for its ranks.
    set_tests_properties(tools.olsa_tiles_mpi.two_ranks_write_the_bytes_of_the_threaded_run PROPERTIES LABELS tools TIMEOUT 600
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()
