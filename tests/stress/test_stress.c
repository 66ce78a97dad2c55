/*
 * test_stress.c - the small stress run of `make test`: 12 generated
 * airfoils (at most 600 points per surface) x 4 recipes through the
 * checker (stress_driver.h), then the 35 shipped airfoil files with the
 * cleanup preset. Ends with "test_stress: N passed, N failed" over both
 * (runs that kept every promise vs not). The large run is `make stress`.
 */
#include "tests/stress/stress_driver.h"

#include <stdio.h>

int
main(void)
{
    const char *gen[] = {
        "test_stress", "--count",      "12",       "--recipes",
        "4",           "--max-points", "600",      "--time-limit",
        "10000",       "--name",       "generated"};
    const char *files[] = {"test_stress", "--airfoils", "tests/data/airfoils",
                           "--name", "shipped"};
    /* each part prints its own summary; the totals close the program */
    int p1 = 0, f1 = 0, p2 = 0, f2 = 0;
    int a = stress_driver_run(11, gen, &p1, &f1);
    int b = stress_driver_run(5, files, &p2, &f2);
    printf("test_stress: %d passed, %d failed\n", p1 + p2, f1 + f2);
    return a > 1 || b > 1 ? 2 : (f1 + f2 > 0);
}
