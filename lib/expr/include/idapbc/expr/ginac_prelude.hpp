// Included ahead of every translation unit that uses GiNaC (-include, set on idapbc_cas in
// CMakeLists.txt): before any of GiNaC's class headers is seen.
#pragma once

#include <ginac/archive.h>

// Each of GiNaC's class headers declares its unarchiver with GINAC_DECLARE_UNARCHIVER, which
// also defines a static instance in every translation unit that includes the header: a
// constructor and a destructor (registered with atexit) per class, 53 of them, in each of our
// translation units. An instance only makes sure that the class's unarchiver is registered
// before an archive is read; GiNaC's own translation units define one for each of its classes,
// and we read no archive. So here the macro declares the class alone: in the CLI 2,550 static
// constructions and as many exit handlers fewer (3,039 instances were 489), the same table of
// unarchivers.
#undef GINAC_DECLARE_UNARCHIVER
#define GINAC_DECLARE_UNARCHIVER(classname) \
  class classname##_unarchiver {            \
    static int usecount;                    \
                                            \
   public:                                  \
    static GiNaC::basic* create();          \
    classname##_unarchiver();               \
    ~classname##_unarchiver();              \
  }
