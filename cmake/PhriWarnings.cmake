# phri_target_warnings(target): strict warnings on phri's own code (not on generated code).
function(phri_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
  if(PHRI_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
