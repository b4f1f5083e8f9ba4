# At the engineer's desk: install and .deb, the scene schema and starting scenes, the CSV
# tables, the PDF report and the ParaView script. Python tests run by Debian's python3, which
# has python3-jsonschema, python3-vtk9 and the csv module (scripts/setup).
set(RIPRAP_DESK_PYTHON /usr/bin/python3)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME desk_scene_files COMMAND ${RIPRAP_DESK_PYTHON} ${here}/scene_files_test.py
         $<TARGET_FILE:riprap> ${PROJECT_SOURCE_DIR})
add_test(NAME desk_tables COMMAND ${RIPRAP_DESK_PYTHON} ${here}/tables_test.py $<TARGET_FILE:riprap>)
add_test(NAME desk_pdf COMMAND ${RIPRAP_DESK_PYTHON} ${here}/pdf_test.py $<TARGET_FILE:riprap>)
add_test(NAME desk_paraview_script COMMAND ${RIPRAP_DESK_PYTHON} ${here}/paraview_script_test.py
         $<TARGET_FILE:riprap> ${PROJECT_SOURCE_DIR}/.cache/paraview)
add_test(NAME desk_install COMMAND ${RIPRAP_DESK_PYTHON} ${here}/install_test.py
         $<TARGET_FILE:riprap> ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(desk_scene_files desk_tables desk_pdf desk_paraview_script desk_install
                     PROPERTIES LABELS desk)
set_tests_properties(desk_paraview_script PROPERTIES SKIP_RETURN_CODE 77)
