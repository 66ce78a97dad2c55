// examples.js - the bundled example airfoils: a few files of
// tests/data/airfoils/ (provenance in its MANIFEST.md), built into the
// bundle as text so that the page needs nothing from elsewhere.

import rae2822 from '../../tests/data/airfoils/rae2822.dat';
import sc20714 from '../../tests/data/airfoils/sc20714.dat';
import nasasc20714 from '../../tests/data/airfoils/nasasc2-0714.dat';
import n0012 from '../../tests/data/airfoils/n0012.dat';
import clarky from '../../tests/data/airfoils/clarky_lednicer.dat';
import naca63412 from '../../tests/data/airfoils/naca63412_lednicer.dat';

export const EXAMPLES = [
    { name: 'rae2822.dat', label: 'RAE 2822, 129 points, Selig', text: rae2822 },
    { name: 'sc20714.dat', label: 'NASA SC(2)-0714, 205 points, noisy', text: sc20714 },
    { name: 'nasasc2-0714.dat', label: 'NASA SC(2)-0714 model, 97 points, noisy', text: nasasc20714 },
    { name: 'n0012.dat', label: 'NACA 0012, 131 points', text: n0012 },
    { name: 'clarky_lednicer.dat', label: 'Clark Y, 122 points, Lednicer', text: clarky },
    { name: 'naca63412_lednicer.dat', label: 'NACA 63-412, 52 points, Lednicer', text: naca63412 },
];
