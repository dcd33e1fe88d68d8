// The fit report (smoothsketch eval) lives here.
