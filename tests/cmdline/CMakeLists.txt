# The command-line wrapper (bench/cmdline) parsing through CLI11: option kinds, checks, required /
# needs / excludes, groups, subcommands, --help.
hgv_add_test(cmdline_app_test LABEL unit
  SOURCES app_test.cc
  LIBS hgv_cmdline)
