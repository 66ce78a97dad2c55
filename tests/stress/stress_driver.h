/*
 * stress_driver.h - the stress run shared by build/cfacs-stress and the
 * small run in `make test`: a population (generated, or an external one
 * in gen_stress.py's layout) times recipes, each run checked by
 * stress_check_run, then a summary (outcomes, broken promises with case,
 * recipe and step, time and factorization distributions) ending in
 * "<name>: N passed, N failed". Prints on stdout; single-threaded.
 */
#ifndef CFACS_TESTS_STRESS_DRIVER_H
#define CFACS_TESTS_STRESS_DRIVER_H

/* Runs the stress test with command-line options (argv[0] ignored):
 *   --seed S --count N --recipes K --max-points P --time-limit MS
 *   --cases DIR --only ID --verbose --name NAME --dump DIR
 *   --airfoils DIR --list
 * (--dump writes the generated cases in gen_stress.py's layout, so that
 * `cfacs smooth --recipe DIR/recipes/ID_K.json DIR/cases/ID.dat` and
 * --cases DIR reproduce them; --airfoils DIR runs every DIR/ *.dat file
 * with the cleanup preset only; --list prints the generated cases and
 * their recipes without running them.)
 * Returns the exit status: 0 when every run kept every promise, 1 when
 * some did not, 2 for bad options or an unreadable population. */
int stress_driver_main(int argc, const char *const *argv);

/* stress_driver_main that also returns the runs that kept every promise
 * (passed) and those that did not (failed). */
int stress_driver_run(int argc, const char *const *argv, int *passed,
                      int *failed);

#endif /* CFACS_TESTS_STRESS_DRIVER_H */
