<?xml version="1.0" encoding="UTF-8"?>
<commonRoad timeStepSize="1e308" commonRoadVersion="2020a" author="frenetix" affiliation="frenetix" source="hand-written fuzz edge case" benchmarkID="ZAM_Fuzz-1_1_T-1" date="2026-12-17">
  <lanelet id="1">
    <leftBound><point><x>nan</x><y>1.5</y></point><point><x>1e309</x><y>1.5</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.5</y></point><point><x>-inf</x><y>-1.5</y></point></rightBound>
  </lanelet>
</commonRoad>
