// SK_X86_64_V3_CLONES: put before a hot function to also compile it for x86-64-v3 (AVX2 + FMA),
// the variant picked at load time when the CPU has those features (GCC function multiversioning,
// through an ifunc). Empty elsewhere: with Clang, off x86-64 and in sanitizer builds, whose
// instrumentation and ifunc resolvers do not mix.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define SK_X86_64_V3_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SK_X86_64_V3_CLONES
#endif
