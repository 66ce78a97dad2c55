/*
 * numfmt.h - shortest round-trip formatting of doubles for JSON and
 * coordinate files.
 *
 * numfmt_double writes the shortest decimal string that strtod reads back
 * to the bit-identical double, in the C locale, JSON-compatible (no "inf",
 * no "nan": those are refused), e.g. "0.1", "-2.5e-07", "1e+300", "0".
 * Negative zero is written "-0". Reentrant, no allocation, no global state.
 *
 * Layout. Let X be the decimal exponent of the leading digit (v ~ d.ddd *
 * 10^X). For -5 <= X <= 15, i.e. 1e-05 <= |v| < 1e+16, the number is
 * written plain: "0.00001", "0.001234", "123.5", "1000000000000000", so
 * every integer up to 2^53 ~ 9.0e15 (where doubles hold all integers)
 * prints as one. Outside that range it is written d[.ddd]e+XX or d[.ddd]e-XX,
 * with an exponent of at least two digits, as printf's %e does: "1.5e-07",
 * "1e+16", "5e-324". There is never a trailing '.' or a trailing zero
 * after the '.'. Among the shortest strings the one nearest v is chosen,
 * with ties going to the even last digit. At most 24 characters.
 */
#ifndef CFACS_API_NUMFMT_H
#define CFACS_API_NUMFMT_H

#include <stddef.h>

/* Enough for any finite double in the shortest form plus the NUL. */
#define NUMFMT_BUFSIZE 32

/* Formats v into buf (at least NUMFMT_BUFSIZE bytes) and NUL-terminates it.
 * Returns the number of characters written (excluding the NUL), or 0 when
 * v is not finite (buf then holds ""). */
size_t numfmt_double(double v, char *buf);

#endif /* CFACS_API_NUMFMT_H */
