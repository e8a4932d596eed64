# Run as a script after fastddsgen: removes the type-object registration that
# fastddsgen 2.3 puts in every generated default constructor. It re-adds all
# of a file's type objects to the TypeObjectFactory (map lookups under a lock)
# on EVERY message construction: ~86k instructions per MuscleState, most of a
# same-process round trip. The runtime registers type objects once per type
# instead (MessageTraits::register_type_object, called by Participant::topic).
#   cmake -DGENERATED_DIR=<dir> -DIDL_NAMES="a;b" -P StripTypeRegistration.cmake
foreach(name IN LISTS IDL_NAMES)
  set(file "${GENERATED_DIR}/${name}.cxx")
  file(READ "${file}" text)
  string(REGEX REPLACE "// Just to register all known types[ \t\r\n]*register[A-Za-z0-9_]*Types\\(\\);"
                       "// Type objects are registered once by the icosa runtime." text "${text}")
  file(WRITE "${file}" "${text}")
endforeach()
