# Bad-input tests: each folder of <folder>/ breaks a copy of a tutorial (damBreak unless
# TUTORIAL names another) with its script `break`, may give the application extra arguments
# (`args`, one per line) and lists in `expect` what the error message must contain. The
# application must fail, say so clearly, and write nothing. With a GENERATOR, the tutorial is
# generated before it is broken (the solver and the post-processor need particles to start from).
function(mps_bad_input_tests folder app)
    cmake_parse_arguments(PARSE_ARGV 2 BAD "" "GENERATOR;TUTORIAL" "")
    file(GLOB cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*)
    set(generator "")
    if(BAD_GENERATOR)
        set(generator $<TARGET_FILE:${BAD_GENERATOR}>)
    endif()
    if(NOT BAD_TUTORIAL)
        set(BAD_TUTORIAL damBreak)
    endif()
    foreach(casedef IN LISTS cases)
        if(IS_DIRECTORY ${casedef})
            get_filename_component(name ${casedef} NAME)
            add_test(NAME badInput.${app}.${name}
                COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkBadInput $<TARGET_FILE:${app}>
                        ${PROJECT_SOURCE_DIR}/tutorials/${BAD_TUTORIAL} ${casedef} ${generator})
        endif()
    endforeach()
endfunction()

mps_bad_input_tests(badInput mpsGenerateParticles)
mps_bad_input_tests(badInputSolver mpsFoam GENERATOR mpsGenerateParticles)
mps_bad_input_tests(badInputPostProcess mpsPostProcess GENERATOR mpsGenerateParticles)
mps_bad_input_tests(badInputSpectrum mpsStepSpectrum GENERATOR mpsGenerateParticles)
mps_bad_input_tests(badInputSpectrumBodies mpsStepSpectrum GENERATOR mpsGenerateParticles
                    TUTORIAL scottRussellWaveGenerator)
mps_bad_input_tests(badInputBodies mpsGenerateParticles TUTORIAL scottRussellWaveGenerator)
mps_bad_input_tests(badInputMotion mpsFoam GENERATOR mpsGenerateParticles
                    TUTORIAL scottRussellWaveGenerator)
mps_bad_input_tests(badInputRunup mpsGenerateParticles TUTORIAL solitaryWaveRunup)
mps_bad_input_tests(badInputStudy mpsStudy)

# Every scalar key of every tutorial dictionary, given a value of the wrong type, is reported by
# the application that reads it (file, line, key) in -dry-run: tests/cases/checkEveryKey.
foreach(tutorial damBreak scottRussellWaveGenerator solitaryWaveRunup standingWave taylorGreen)
    add_test(NAME everyKey.${tutorial}.generateParticlesDict
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey $<TARGET_FILE:mpsGenerateParticles>
                ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} system/generateParticlesDict.yaml)
    foreach(dict system/controlDict system/mpsSchemes system/mpsSolution system/functions
                 constant/transportProperties constant/momentumTransport constant/dynamicMotion)
        if(EXISTS ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}/${dict}.yaml)
            get_filename_component(name ${dict} NAME)
            add_test(NAME everyKey.${tutorial}.${name}
                COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey $<TARGET_FILE:mpsFoam>
                        ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} ${dict}.yaml
                        $<TARGET_FILE:mpsGenerateParticles>)
        endif()
    endforeach()
endforeach()

# Every number of every tutorial dictionary, given a non-finite value (refused), or -1, 0 or 1e30
# (accepted or refused with the accepted range, as the reviewed everyKeyRange/<tutorial>/
# <dictionary>.expected says), in -dry-run: tests/cases/checkEveryKeyRange.
foreach(tutorial damBreak scottRussellWaveGenerator solitaryWaveRunup standingWave taylorGreen)
    set(expected ${CMAKE_CURRENT_SOURCE_DIR}/everyKeyRange/${tutorial})
    add_test(NAME everyKeyRange.${tutorial}.generateParticlesDict
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKeyRange $<TARGET_FILE:mpsGenerateParticles>
                ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} system/generateParticlesDict.yaml
                ${expected}/generateParticlesDict.expected)
    foreach(dict system/controlDict system/mpsSchemes system/mpsSolution system/functions
                 constant/transportProperties constant/momentumTransport constant/dynamicMotion)
        get_filename_component(name ${dict} NAME)
        # a dictionary without numbers (damBreak's momentumTransport: model: constant) has none
        if(EXISTS ${expected}/${name}.expected)
            add_test(NAME everyKeyRange.${tutorial}.${name}
                COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKeyRange $<TARGET_FILE:mpsFoam>
                        ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} ${dict}.yaml
                        ${expected}/${name}.expected $<TARGET_FILE:mpsGenerateParticles>)
        endif()
    endforeach()
endforeach()

# Every key of every tutorial dictionary (block keys, keys of one-line flow maps), misspelt, is
# refused naming the file, its line and the misspelling, unless it is a name the user chooses; and
# deleted (with its block), is either defaulted (echoed as "(default)" in the dry run) or refused
# naming the file and the key, as the reviewed everyKeyMisspelt/ and everyKeyMissing/<tutorial>/
# <dictionary>.expected say: tests/cases/checkEveryKeyMisspelt and checkEveryKeyMissing.
foreach(kind Misspelt Missing)
    foreach(tutorial damBreak scottRussellWaveGenerator solitaryWaveRunup standingWave taylorGreen)
        set(expected ${CMAKE_CURRENT_SOURCE_DIR}/everyKey${kind}/${tutorial})
        add_test(NAME everyKey${kind}.${tutorial}.generateParticlesDict
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey${kind}
                    $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}
                    system/generateParticlesDict.yaml ${expected}/generateParticlesDict.expected)
        foreach(dict system/controlDict system/mpsSchemes system/mpsSolution system/functions
                     constant/transportProperties constant/momentumTransport
                     constant/dynamicMotion)
            if(EXISTS ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}/${dict}.yaml)
                get_filename_component(name ${dict} NAME)
                add_test(NAME everyKey${kind}.${tutorial}.${name}
                    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey${kind} $<TARGET_FILE:mpsFoam>
                            ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} ${dict}.yaml
                            ${expected}/${name}.expected $<TARGET_FILE:mpsGenerateParticles>)
            endif()
        endforeach()
    endforeach()
endforeach()

# The study dictionaries (mpsStudy --dict): wrong types, out-of-range numbers (the swept values
# too: mpsStudy checks each on a copy of the case), misspelt and missing keys. The last three
# cost about 15 minutes of one core (every accepted change checks each swept value with the
# generator and the solver): labelled studySweep, run by .ci/run after ./Alltest, which leaves
# them out (ctest -L studySweep in build/release runs them).
foreach(tutorial damBreak scottRussellWaveGenerator solitaryWaveRunup standingWave taylorGreen)
    file(GLOB studies RELATIVE ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}
         ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}/system/study*.yaml)
    foreach(study IN LISTS studies)
        get_filename_component(name ${study} NAME_WE)
        set(case ${PROJECT_SOURCE_DIR}/tutorials/${tutorial})
        add_test(NAME everyKey.${tutorial}.${name}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey $<TARGET_FILE:mpsStudy> ${case}
                    ${study})
        foreach(kind Range Misspelt Missing)
            set(expected ${CMAKE_CURRENT_SOURCE_DIR}/everyKey${kind}/${tutorial}/${name}.expected)
            if(EXISTS ${expected})
                add_test(NAME everyKey${kind}.${tutorial}.${name}
                    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkEveryKey${kind}
                            $<TARGET_FILE:mpsStudy> ${case} ${study} ${expected})
                set_tests_properties(everyKey${kind}.${tutorial}.${name}
                                     PROPERTIES LABELS studySweep)
            endif()
        endforeach()
    endforeach()
endforeach()

# mpsStepSpectrum on an exact answer: the explicit viscous step's relative mode of two particles.
add_test(NAME tool.stepSpectrum.viscousLimit
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkStepSpectrum $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsStepSpectrum>)

# mpsLatticeStability --slab: KF6 at 2.1 l0 lets the top row (row 7 of 8) of a still layer slide
# (docs/stability.md "The free surface and the bed"); a layer of one row is refused.
add_test(NAME tool.latticeStability.slab
    COMMAND $<TARGET_FILE:mpsLatticeStability> --slab 8 --kernel KF6 --radius 2.1 --samples 12)
set_tests_properties(tool.latticeStability.slab PROPERTIES
    PASS_REGULAR_EXPRESSION "KF6 +2\\.10 +-0\\.[0-9]+ +[0-9.]+ +7 +0\\.[5-9]")
add_test(NAME tool.latticeStability.slabOfOneRow
    COMMAND $<TARGET_FILE:mpsLatticeStability> --slab 1)
set_tests_properties(tool.latticeStability.slabOfOneRow PROPERTIES
    PASS_REGULAR_EXPRESSION "error: --slab: a layer needs at least 2 rows")

# The default tutorial generates, and ParaView's collection lists time 0.
add_test(NAME tutorial.damBreak.generate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTutorialGenerate
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)
add_test(NAME tutorial.standingWave.generate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTutorialGenerate
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/standingWave)
add_test(NAME tutorial.taylorGreen.generate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTutorialGenerate
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/taylorGreen)

# The dam-break validation script: exact errors of synthetic surge fronts, and a PNG plot.
add_test(NAME tutorial.damBreak.compareFront
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCompareFront ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# The standing-wave script: the period and the decay of synthetic gauge tables.
add_test(NAME tutorial.standingWave.standingWave
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkStandingWave ${PROJECT_SOURCE_DIR}/tutorials/standingWave)

# The accuracy cases' scripts (tests/cases/flatBedSolitary, stillTankSquare) on synthetic tables.
add_test(NAME case.validationScripts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCaseScripts)

# The Taylor-Green script: the decay fit and the errors of a synthetic table.
add_test(NAME tutorial.taylorGreen.taylorGreen
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTaylorGreen ${PROJECT_SOURCE_DIR}/tutorials/taylorGreen)

# The dam-break impact-noise script: the noise and peaks of synthetic probe tables.
add_test(NAME tutorial.damBreak.impactNoise
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkImpactNoise ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# The dam-break Figure 4 script: the heights of a synthetic profile, a failed run's reason.
add_test(NAME tutorial.damBreak.figure4
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFigure4 ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# The Scott Russell validation script: Table 3, amplitude, vortex and KdV on synthetic tables.
add_test(NAME tutorial.scottRussell.table3
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTable3
            ${PROJECT_SOURCE_DIR}/tutorials/scottRussellWaveGenerator)

# The run-up validation script: wave checks, the paper's t = 0 and Table 4 on synthetic tables.
add_test(NAME tutorial.solitaryWaveRunup.table4
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTable4
            ${PROJECT_SOURCE_DIR}/tutorials/solitaryWaveRunup)

# The run-up tutorial's lattice sweep on two pairs: the still tank and the flat-bed wave read as
# docs/validation-stability.md, "Still water against a travelling wave", says (KF1 at 1.9 l0 holds
# still water and loses the wave; KF6 the reverse).
add_test(NAME tutorial.solitaryWaveRunup.latticeSweep
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkLatticeSweep $<TARGET_FILE_DIR:mpsFoam>
            ${PROJECT_SOURCE_DIR}/tutorials/solitaryWaveRunup)

# A full disk (a file-size limit): a clear error, no half-written time, the .pvd intact.
add_test(NAME solver.fullDisk
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFullDisk $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsFoam> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# A read-only case fails before the first step (skipped where it cannot be made read-only).
add_test(NAME solver.readOnlyCase
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkReadOnly $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsFoam> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)
set_tests_properties(solver.readOnlyCase PROPERTIES SKIP_RETURN_CODE 77)

# SIGTERM stops a run cleanly with its state written.
add_test(NAME solver.stopOnSignal
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkSignal $<TARGET_FILE:mpsFoam>
            $<TARGET_FILE:mpsGenerateParticles> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# mpsStudy: a two-run sweep, reruns that skip finished runs, and an interrupted study.
add_test(NAME study.tinySweep
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkStudy $<TARGET_FILE:mpsStudy>
            ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# kill -9 at random moments never leaves a corrupt time; the run continues from the latest.
add_test(NAME solver.killNineLeavesNoCorruptTime
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkKill $<TARGET_FILE:mpsFoam>
            $<TARGET_FILE:mpsGenerateParticles> $<TARGET_FILE:mpsPostProcess>
            ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# One case, one writer: a second run on a running case is refused, a dead run's lock taken over.
add_test(NAME solver.caseLock
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCaseLock $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsFoam> $<TARGET_FILE:mpsPostProcess>
            ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# A continued run on a touched case: a deleted time dropped from the collection, a killed writer's
# temporaries removed, the function objects' tables continued (the straight run's rows).
add_test(NAME solver.restartOnATouchedCase
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkRestart $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsFoam> ${PROJECT_SOURCE_DIR}/tutorials/damBreak)

# mpsPostProcess with no option on a solved case, and nothing left of a run that fails half-way.
add_test(NAME postProcess.solvedCase
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkPostProcess $<TARGET_FILE:mpsGenerateParticles>
            $<TARGET_FILE:mpsFoam> $<TARGET_FILE:mpsPostProcess>
            ${PROJECT_SOURCE_DIR}/tutorials/damBreak)
