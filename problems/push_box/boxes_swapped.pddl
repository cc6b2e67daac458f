; Boxes in the other order: B to the right of A. B is not in the way of pushing A leftwards,
; so the plan the planner finds first also works geometrically (no replan).
(define (problem boxes_swapped)
  (:domain push_box)
  (:objects
    box-a box-b - box
    thing - item)
  (:init
    (holding thing))
  (:goal (pushed-aside box-a)))
