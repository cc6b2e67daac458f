; The task of sec. 6.4 (fig. 13 a): boxes A and B side by side on the table, B to the left of
; A; something in the hand. The problem does not say that B is in A's way: that is found
; geometrically, when pushing A collides with B (see README.md).
(define (problem paper_task)
  (:domain push_box)
  (:objects
    box-a box-b - box
    thing - item)
  (:init
    (holding thing))
  (:goal (pushed-aside box-a)))
