arena: {width_m: 1e20}
