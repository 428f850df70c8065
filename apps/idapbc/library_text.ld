/* The libraries' code first, at a fixed address: GiNaC, CLN, GMP and the C and C++ runtime
   (what a run spends most of its time in) then keep their places, and the alignment of their
   loops, whatever our own code becomes. Placed after them, our code's cold and start-up parts
   moved them by a few bytes at each change, and that alone moved furuta's time by up to 9 %
   (92 to 101 ms, the same instructions). As in the default script, the code run once at
   start-up is kept together, apart from the rest. An addition to the default script (INSERT). */
SECTIONS
{
  .text.libs ALIGN(0x1000) :
  {
    /* rarely run */
    *libginac.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libcln.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libgmp.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libstdc++.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libc.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libm.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libgcc.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *libgcc_eh.a:*(.text.unlikely .text.*_unlikely .text.unlikely.*)
    /* run once, at start-up */
    *libginac.a:*(.text.startup .text.startup.*)
    *libcln.a:*(.text.startup .text.startup.*)
    *libgmp.a:*(.text.startup .text.startup.*)
    *libstdc++.a:*(.text.startup .text.startup.*)
    *libc.a:*(.text.startup .text.startup.*)
    *libm.a:*(.text.startup .text.startup.*)
    *libgcc.a:*(.text.startup .text.startup.*)
    *libgcc_eh.a:*(.text.startup .text.startup.*)
    /* the rest */
    *libginac.a:*(.text .text.*)
    *libcln.a:*(.text .text.*)
    *libgmp.a:*(.text .text.*)
    *libstdc++.a:*(.text .text.*)
    *libc.a:*(.text .text.*)
    *libm.a:*(.text .text.*)
    *libgcc.a:*(.text .text.*)
    *libgcc_eh.a:*(.text .text.*)
  }
}
INSERT BEFORE .text;
