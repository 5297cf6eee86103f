"""Independent oracles: exact rational (fractions.Fraction) or mpmath computations that share
no code with any reference implementation. Vector generators take expected values from here."""
