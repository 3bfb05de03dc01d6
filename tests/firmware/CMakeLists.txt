# The firmware binary answers --version and --help (it runs under qemu in a cross build too).
add_test(NAME "fidseek --version names the linked libraries" COMMAND fidseek --version)
set_tests_properties("fidseek --version names the linked libraries" PROPERTIES
  PASS_REGULAR_EXPRESSION "fidseek ${PROJECT_VERSION}.*ncurses.*libserialport")
add_test(NAME "fidseek --help lists the options" COMMAND fidseek --help)
set_tests_properties("fidseek --help lists the options" PROPERTIES PASS_REGULAR_EXPRESSION "--version")
add_test(NAME "fidseek rejects an unknown argument" COMMAND fidseek --bogus)
set_tests_properties("fidseek rejects an unknown argument" PROPERTIES WILL_FAIL ON)
