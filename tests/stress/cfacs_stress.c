/*
 * cfacs_stress.c - build/cfacs-stress, the property-based stress test of
 * issue 11 by hand (`make stress`): see stress_driver.h for the options.
 */
#include "stress_driver.h"

int
main(int argc, char **argv)
{
    return stress_driver_main(argc, (const char *const *)argv);
}
