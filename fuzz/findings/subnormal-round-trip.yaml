arena: {width_m: 0x1p-1074}
