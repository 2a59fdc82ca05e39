# Tools: secperc_sim (synthetic RGB-D sequences), secperc (segment / sec / recognise / reason).
