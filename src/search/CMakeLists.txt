# untrusted search (Groebner bases with cofactors); filled in by its own change
