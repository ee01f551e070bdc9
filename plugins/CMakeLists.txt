# Contact plug-ins (include/demkit/contact_plugin.h), built as MODULE libraries:
#   demkit_plugin_eepa_correct  plugins/example/eepa_correct.c, SPEC §1/§2 (must pass)
#   demkit_plugin_eepa_faulty   the LAMMPS-epa mistake (reload from the adhesive branch on the
#                               old k2 line), eepa_correct.c with DEMKIT_MUTANT=1
#   demkit_mutant_<id>          the mutation self-test catalogue (plugins/README.md)
#   demkit_variant_<id>         correct-but-different forms of the law (must pass, ditto)
enable_language(C)

# The ABI header as a target, exported for plug-in authors (find_package(demkit) ->
# demkit::plugin_abi).
add_library(demkit_plugin_abi INTERFACE)
add_library(demkit::plugin_abi ALIAS demkit_plugin_abi)
target_include_directories(demkit_plugin_abi INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(demkit_plugin_abi PROPERTIES EXPORT_NAME plugin_abi)

function(demkit_add_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE demkit_plugin_abi m)
  set_target_properties(${target} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                        C_VISIBILITY_PRESET hidden PREFIX "lib"
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

demkit_add_plugin(demkit_plugin_eepa_correct example/eepa_correct.c)
demkit_add_plugin(demkit_plugin_eepa_faulty example/eepa_correct.c)
target_compile_definitions(demkit_plugin_eepa_faulty PRIVATE DEMKIT_MUTANT=1
                           "DEMKIT_MUTANT_NAME=\"eepa-faulty\"")

# For the CLI contract: a plug-in of another ABI version must be refused.
demkit_add_plugin(demkit_plugin_abi_mismatch tests/abi_mismatch.c)

# The mutation catalogue: number:id (ids = verify's fault names where the trace recogniser
# knows the fault; the tangential ones only verify plugin can catch).
set(DEMKIT_MUTANTS
  "0:control"
  "1:adhesive-no-update"
  "2:adhesive-update-linear"
  "3:virgin-update-linear"
  "4:damping-sign"
  "5:damping-k2"
  "6:damping-body-mass"
  "7:no-history-reset"
  "8:f0-sign"
  "9:kadh-as-ratio"
  "10:chi-ignored"
  "11:limit-force-ignores-kadh"
  "12:limit-force-missing"
  "13:unload-on-k1"
  "14:k2-as-ratio"
  "15:damping-missing"
  "16:friction-total-normal"
  "17:dashpot-while-sliding"
  "18:adhesive-update-sign")
# One plug-in per catalogue entry "number:id": target demkit_<kind>_<id with '_' for '-'> built
# from SOURCE with -DDEMKIT_<KIND>=number -DDEMKIT_<KIND>_NAME="id"; the targets in OUT.
function(demkit_add_catalogue kind source entries out)
  string(TOUPPER ${kind} KIND)
  set(targets "")
  foreach(m IN LISTS entries)
    string(REPLACE ":" ";" m "${m}")
    list(GET m 0 num)
    list(GET m 1 id)
    string(REPLACE "-" "_" tid ${id})
    demkit_add_plugin(demkit_${kind}_${tid} ${source})
    target_compile_definitions(demkit_${kind}_${tid} PRIVATE DEMKIT_${KIND}=${num}
                               "DEMKIT_${KIND}_NAME=\"${id}\"")
    list(APPEND targets demkit_${kind}_${tid})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
demkit_add_catalogue(mutant example/eepa_correct.c "${DEMKIT_MUTANTS}" DEMKIT_MUTANT_TARGETS)
set(DEMKIT_MUTANTS ${DEMKIT_MUTANTS} PARENT_SCOPE)
set(DEMKIT_MUTANT_TARGETS ${DEMKIT_MUTANT_TARGETS} PARENT_SCOPE)

# The false-alarm catalogue: number:id of plugins/variants/eepa_variants.h, every one the
# correct law written another way (verify/tests/test_variants.cpp: each must pass).
set(DEMKIT_VARIANTS
  "0:plain"
  "1:adhesive-sum-bracketed"
  "2:limit-zero-on-adhesive"
  "3:store-delta-p"
  "4:branch-by-force"
  "5:update-via-force"
  "6:pow-via-exp"
  "7:spring-as-displacement"
  "8:damping-form"
  "9:limit-per-branch"
  "10:sum-order"
  "11:normal-only")
demkit_add_catalogue(variant variants/eepa_variant.c "${DEMKIT_VARIANTS}" DEMKIT_VARIANT_TARGETS)
set(DEMKIT_VARIANTS ${DEMKIT_VARIANTS} PARENT_SCOPE)
set(DEMKIT_VARIANT_TARGETS ${DEMKIT_VARIANT_TARGETS} PARENT_SCOPE)
