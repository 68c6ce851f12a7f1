# Warnings on everywhere, as errors only where asked (CI keeps the tree clean).
option(GFX_WERROR "Treat warnings as errors" OFF)
set(GFX_WARNING_FLAGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND GFX_WARNING_FLAGS -Wshadow=local)  # GCC's; Clang has no such level
endif()
list(APPEND GFX_WARNING_FLAGS -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string`
    # at -O2 (GCC bug 105329), a false positive in code we do not own.
    list(APPEND GFX_WARNING_FLAGS -Wno-restrict)
endif()
if(GFX_WERROR)
    list(APPEND GFX_WARNING_FLAGS -Werror)
endif()

option(GFX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GFX_SANITIZE)
    add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=address,undefined;-fno-omit-frame-pointer;-fno-sanitize-recover=undefined>")
    # The sanitizers' instrumentation makes GCC 12 see "maybe uninitialized"
    # members inside libstdc++'s <regex> and <functional>: false positives in
    # code we do not own, which -Werror would turn into a failed build.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        list(APPEND GFX_WARNING_FLAGS -Wno-maybe-uninitialized)
    endif()
    add_link_options(-fsanitize=address,undefined)
endif()

# gfx_target_warnings(<target>): our own code gets the full warning set;
# third-party headers come in as system includes and stay quiet.
function(gfx_target_warnings target)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${GFX_WARNING_FLAGS}>)
endfunction()
