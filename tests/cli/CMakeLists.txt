add_test(NAME cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py --strata $<TARGET_FILE:strata_cli>
                          --workdir ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME cli_render COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_test.py --strata $<TARGET_FILE:strata_cli>
                                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_render)
add_test(NAME cli_scene COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_test.py --strata $<TARGET_FILE:strata_cli>
                                --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_scene)
add_test(NAME cli_pieces COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pieces_test.py --strata $<TARGET_FILE:strata_cli>
                                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_pieces)
add_test(NAME cli_contract COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/contract_test.py
                                   --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_contract)
add_test(NAME cli_field_filters COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/field_filters_test.py
                                        --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_fields)
