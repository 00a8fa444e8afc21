<?xml version="1.0" encoding="UTF-8"?>
<CommonRoadSolution benchmark_id="KS1:TR1:ZAM_Fuzz-1_1_T-1:2020a" computation_time="nan" processor_name="x">
  <ksTrajectory planningProblem="1"><ksState><x>1e400</x><y>0</y>
