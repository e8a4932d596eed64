# Warnings are errors in our own code; generated and third-party code is
# compiled without this (and its headers are included as SYSTEM).
function(icosa_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()
