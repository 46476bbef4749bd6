# The link emulator's pure part: the delay line against an injected clock (times given).
hgv_add_test(delay_line_test LABEL unit
  SOURCES delay_line_test.cc link_spec_test.cc
  LIBS hgv_link)
