icosa_add_gtest(test_security_init SOURCES test_security_init.cpp LIBS icosa::security)
icosa_add_gtest(test_security_files SOURCES test_security_files.cpp LIBS icosa::security)
