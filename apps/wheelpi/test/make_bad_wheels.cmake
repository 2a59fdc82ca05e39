# Makes two copies of the WheelPi test sequence SEQ under OUT: seq_malformed (a wheel line with two columns) and
# seq_short (the wheel file ends after 0.5 s).
foreach(name seq_malformed seq_short)
  file(REMOVE_RECURSE ${OUT}/${name})
  file(COPY ${SEQ}/ DESTINATION ${OUT}/${name})
endforeach()
file(STRINGS ${SEQ}/wheels0/data.csv lines)
list(GET lines 0 header)
list(SUBLIST lines 0 26 first)
string(REPLACE ";" "\n" text "${first}")
file(WRITE ${OUT}/seq_short/wheels0/data.csv "${text}\n")
list(SUBLIST lines 0 10 head)
string(REPLACE ";" "\n" text "${head}")
file(WRITE ${OUT}/seq_malformed/wheels0/data.csv "${text}\n200000000,0.5\n")
