# wavetank::reference: exact and spectral references (FFTW), dispersion
# relations, water-wave physics. Filled by the references issue.
