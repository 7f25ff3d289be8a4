# Bad-input tests: each folder of badInput/ breaks a copy of a tutorial (script `break`) and lists
# in `expect` what the error message must contain. The application must fail, say so clearly, and
# write nothing.
file(GLOB MPS_BAD_CASES LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/badInput/*)
foreach(casedef IN LISTS MPS_BAD_CASES)
    if(IS_DIRECTORY ${casedef})
        get_filename_component(name ${casedef} NAME)
        add_test(NAME badInput.mpsGenerateParticles.${name}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkBadInput
                    $<TARGET_FILE:mpsGenerateParticles>
                    ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${casedef})
    endif()
endforeach()

# The default tutorial generates, and ParaView's collection lists time 0.
add_test(NAME tutorial.damBreak.generate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTutorialGenerate
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# The dam-break validation script: exact errors of synthetic surge fronts, and a PNG plot.
add_test(NAME tutorial.damBreak.compareFront
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCompareFront ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# Bad input to the solver: the tutorial is generated first, then broken; mpsFoam must fail before
# it writes anything.
file(GLOB MPS_BAD_SOLVER_CASES LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/badInputSolver/*)
foreach(casedef IN LISTS MPS_BAD_SOLVER_CASES)
    if(IS_DIRECTORY ${casedef})
        get_filename_component(name ${casedef} NAME)
        add_test(NAME badInput.mpsFoam.${name}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkBadInput
                    $<TARGET_FILE:mpsFoam>
                    ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${casedef}
                    $<TARGET_FILE:mpsGenerateParticles>)
    endif()
endforeach()

# SIGTERM stops a run cleanly with its state written.
add_test(NAME solver.stopOnSignal
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkSignal $<TARGET_FILE:mpsFoam>
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)
