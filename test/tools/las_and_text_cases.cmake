# LAS and text clouds with headers through the tools (included by CMakeLists.txt). The shared
# airborne cloud share/samp54.txt (cm precision) is converted to LAS by las_from_text (scale 0.01,
# offset at its minimum, its class column as the LAS class): the meshes of both inputs must be
# byte-identical, and -classes 0 on the LAS must give the mesh of the text's class-0 lines.
if(NOT TARGET olsa_reconstruct)
  return()
endif()
add_executable(las_from_text las_from_text.cpp)
target_include_directories(las_from_text PRIVATE "${PROJECT_SOURCE_DIR}/test/io")
olsa_target_warnings(las_from_text)

set(l "${out}/las")
file(MAKE_DIRECTORY "${l}")
set(samp54 "${share}/samp54.txt")
add_test(NAME tools.las.convert_samp54
  COMMAND bash -c "set -e
    '$<TARGET_FILE:las_from_text>' '${samp54}' '${l}/samp54.las' -format 1 -minor 2 -class 0 '${l}/samp54_class0.txt'
    '$<TARGET_FILE:las_from_text>' '${samp54}' '${l}/samp54_14.las' -format 6 -minor 4
    '$<TARGET_FILE:las_from_text>' '${samp54}' '${l}/truncated.las' -format 1 -declare 9000
    '$<TARGET_FILE:las_from_text>' '${samp54}' '${l}/header_size.las' -format 6 -minor 4 -header_size 227
    '$<TARGET_FILE:las_from_text>' '${samp54}' '${l}/compressed.las' -format 1 -laz
    cp '${l}/samp54.las' '${l}/samp54.laz'")
set_tests_properties(tools.las.convert_samp54 PROPERTIES FIXTURES_SETUP las_samp54 LABELS tools)

# The same runs on the text and on both LAS files; every mesh compared with the text's.
set(runs "reconstruct|-vertices|200|-iterations|60000" "reconstruct|-levels|60,120|-iterations|30000|-domain|hull"
         "triangulate")
set(i 0)
foreach(run IN LISTS runs)
  string(REPLACE "|" ";" run "${run}")
  list(POP_FRONT run tool)
  set(level "")
  if(run MATCHES "-levels")  # the finest level's file
    set(level "_120")
  endif()
  foreach(input samp54.txt samp54.las samp54_14.las)
    set(in "${l}/${input}")
    if(input STREQUAL "samp54.txt")
      set(in "${samp54}")
    endif()
    string(REPLACE "." "_" stem "${input}")
    add_test(NAME tools.las.run${i}_${stem}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" ok "${l}/run${i}_${stem}${level}.ply" --
        $<TARGET_FILE:olsa_${tool}> "${in}" "${l}/run${i}_${stem}.ply" ${run} -quiet)
    set_tests_properties(tools.las.run${i}_${stem} PROPERTIES FIXTURES_REQUIRED las_samp54
      FIXTURES_SETUP las_run${i} LABELS tools TIMEOUT 300)
  endforeach()
  set(first "${l}/run${i}_samp54_txt${level}.ply")
  foreach(stem samp54_las samp54_14_las)
    string(REPLACE "samp54_txt" "${stem}" other "${first}")
    add_test(NAME tools.las.run${i}_${stem}_mesh_is_the_text_mesh
      COMMAND "${CMAKE_COMMAND}" -E compare_files "${first}" "${other}")
    set_tests_properties(tools.las.run${i}_${stem}_mesh_is_the_text_mesh PROPERTIES FIXTURES_REQUIRED las_run${i}
      LABELS tools)
  endforeach()
  math(EXPR i "${i} + 1")
endforeach()

# -classes 0 (the ISPRS sample's bare earth) on the LAS is the text's class-0 lines.
foreach(spec "classes|${l}/samp54.las|-classes|0" "class0_text|${l}/samp54_class0.txt")
  string(REPLACE "|" ";" spec "${spec}")
  list(POP_FRONT spec name in)
  add_test(NAME tools.las.${name}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" ok "${l}/${name}.ply" --
      $<TARGET_FILE:olsa_reconstruct> "${in}" "${l}/${name}.ply" -vertices 150 -iterations 40000 ${spec})
  set_tests_properties(tools.las.${name} PROPERTIES FIXTURES_REQUIRED las_samp54 FIXTURES_SETUP las_classes
    LABELS tools TIMEOUT 300)
endforeach()
add_test(NAME tools.las.classes_mesh_is_the_class0_text_mesh
  COMMAND "${CMAKE_COMMAND}" -E compare_files "${l}/classes.ply" "${l}/class0_text.ply")
set_tests_properties(tools.las.classes_mesh_is_the_class0_text_mesh PROPERTIES FIXTURES_REQUIRED las_classes LABELS tools)
add_test(NAME tools.las.classes_are_counted
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" ok "${l}/classes_eval.json" --message " of other classes skipped" --
    $<TARGET_FILE:olsa_evaluate> "${l}/samp54.las" "${l}/classes.ply" -classes 0 -report "${l}/classes_eval.json")
set_tests_properties(tools.las.classes_are_counted PROPERTIES FIXTURES_REQUIRED las_classes LABELS tools TIMEOUT 300)

# Bad LAS input, -classes misused, a header-only text file: a message, exit 1, nothing written.
file(WRITE "${l}/header_only.csv" "//X,Y,Z,R,G,B\n")
foreach(spec
    "truncated|${l}/truncated.las|truncated: the header declares 9000 points of 28 bytes, the file holds 8608"
    "wrong_header_size|${l}/header_size.las|header size 227 is wrong for LAS 1.4 (at least 375)"
    "laz_extension|${l}/samp54.laz|laszip -i in.laz -o out.las"
    "laz_bit|${l}/compressed.las|pdal translate in.laz out.las"
    "header_only_text|${l}/header_only.csv|no points (only the header line 1 '//X,Y,Z,R,G,B'"
    "classes_on_text|${samp54}|-classes needs a .las input|-classes|0"
    "classes_malformed|${l}/samp54.las|-classes needs distinct LAS class codes 0-255|-classes|2,x"
    "classes_absent|${l}/samp54.las|no point of classes 7 (the file has 0 (|-classes|7")
  string(REPLACE "|" ";" spec "${spec}")
  list(POP_FRONT spec name in message)
  foreach(tool reconstruct triangulate evaluate)
    set(second "${l}/bad_${name}_${tool}.ply")
    set(written "${second}")
    if(tool STREQUAL "evaluate")  # the mesh is an input: the report must not be written
      set(second "${l}/run0_samp54_txt.ply")
      set(written "${l}/bad_${name}.json")
      set(spec_tool ${spec} -report "${written}")
    else()
      set(spec_tool ${spec})
    endif()
    add_test(NAME tools.las.bad_${name}_${tool}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh" fail "${written}" --message "${message}" --
        $<TARGET_FILE:olsa_${tool}> "${in}" "${second}" ${spec_tool})
    set_tests_properties(tools.las.bad_${name}_${tool} PROPERTIES FIXTURES_REQUIRED "las_samp54;las_run0"
      LABELS tools TIMEOUT 300)
  endforeach()
endforeach()
