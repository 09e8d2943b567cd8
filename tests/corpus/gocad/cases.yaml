# readers.gocad's bad-input corpus. Each case is a file, named as here, that the reader refuses with
# exactly the message `expected` (its display name first). The tests write every case into a temporary
# folder and read it from there: `text` is the file's content, `bytes` (base64) a binary one.
cases:
  - file: atom_missing_vertex.ts
    expected: "atom_missing_vertex.ts:9: expected the id of a vertex defined before (ATOM copies its position), found '42'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      ATOM 4 42
      TRGL 1 2 4
      END
  - file: bad_esizes.ts
    expected: "bad_esizes.ts:6: expected a component count between 1 and 256, found '0'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      PROPERTIES a
      ESIZES 0
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      END
  - file: bad_role.ts
    expected: "bad_role.ts:4: expected horizon, fault or boundary after basinmesh_role:, found 'layer'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      basinmesh_role:layer
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: bad_zpositive.ts
    expected: "bad_zpositive.ts:7: expected Depth or Elevation after ZPOSITIVE, found 'Up'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      GOCAD_ORIGINAL_COORDINATE_SYSTEM
      NAME Default
      ZPOSITIVE Up
      END_ORIGINAL_COORDINATE_SYSTEM
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: blank_and_comments.ts
    expected: "blank_and_comments.ts:3: expected 'GOCAD TSurf 1' or 'GOCAD Model3d 1', found the end of the file"
    text: |2

      # nothing but a comment
         
  - file: border_missing_vertex.ts
    expected: "border_missing_vertex.ts:11: expected the id of a defined vertex (the next one along the border) in BORDER, found '77'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      BSTONE 1
      BORDER 10 1 77
      END
  - file: degenerate_triangle.ts
    expected: "degenerate_triangle.ts:9: expected three distinct vertices in TRGL, found 'TRGL 1 2 2'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 2
      END
  - file: duplicate_vertex.ts
    expected: "duplicate_vertex.ts:8: expected a vertex id not used before in this object, found '2'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 2 0 1 0
      TRGL 1 2 3
      END
  - file: empty.ts
    expected: "empty.ts:1: expected 'GOCAD TSurf 1' or 'GOCAD Model3d 1', found the end of the file"
    text: ""
  - file: inf_coordinate.ts
    expected: "inf_coordinate.ts:8: expected a finite z coordinate, found '-inf'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 -inf
      TRGL 1 2 3
      END
  - file: letter_in_coordinate.ts
    expected: "letter_in_coordinate.ts:7: expected a finite y coordinate, found '2.5O'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 2.5O 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: missing_vertex.ts
    expected: "missing_vertex.ts:9: expected the id of a vertex defined before in TRGL, found '9'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 9
      END
  - file: model_key_nan.ml
    expected: "model_key_nan.ml:8: expected a y coordinate of the key triangle, found 'nan'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 nan 0
        0 1 0
      REGION 2 r
        +1 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_key_truncated.ml
    expected: "model_key_truncated.ml:9: expected an x coordinate of the key triangle, found 'REGION'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 0 0
      REGION 2 r
        +1 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_layer_bad_region.ml
    expected: "model_layer_bad_region.ml:12: expected REGION ids in LAYER L, found '5'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1 0
      LAYER L
        5 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_missing_object.ml
    expected: "model_missing_object.ml:23: expected a TSurf object named 'c' (listed by TSURF), found the end of the file"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TSURF c
      TFACE 1 boundary a
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_no_end.ml
    expected: "model_no_end.ml:5: expected END closing the Model3d header of line 1, found the end of the file"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
  - file: model_region_bad_face.ml
    expected: "model_region_bad_face.ml:10: expected TFACE ids of this model in REGION 2, found '-7'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1  -7  0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_region_unterminated.ml
    expected: "model_region_unterminated.ml:12: expected a signed id or the 0 ending REGION 2 of line 10, found 'END'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_units_mismatch.ml
    expected: "model_units_mismatch.ml:21: expected AXIS_UNIT m m m as in the rest of the model, found ft ft ft (units are never converted)"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      GOCAD_ORIGINAL_COORDINATE_SYSTEM
      AXIS_UNIT m m m
      ZPOSITIVE Depth
      END_ORIGINAL_COORDINATE_SYSTEM
      TSURF a
      TFACE 1 boundary a
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      GOCAD_ORIGINAL_COORDINATE_SYSTEM
      AXIS_UNIT ft ft ft
      END_ORIGINAL_COORDINATE_SYSTEM
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: model_unknown_surface.ml
    expected: "model_unknown_surface.ml:6: expected the name of a TSURF listed above, found 'b'"
    text: |2
      GOCAD Model3d 1
      HEADER {
      name:m
      }
      TSURF a
      TFACE 1 boundary b
        0 0 0
        1 0 0
        0 1 0
      REGION 2 r
        +1 0
      END
      GOCAD TSurf 1
      HEADER {
      name:a
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: nan_coordinate.ts
    expected: "nan_coordinate.ts:7: expected a finite x coordinate, found 'nan'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 nan 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: object_without_end.ts
    expected: "object_without_end.ts:10: expected END closing the TSurf object of line 1, found 'GOCAD TSurf 1'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: other_gocad_object.ts
    expected: "other_gocad_object.ts:1: expected 'GOCAD TSurf 1' or 'GOCAD Model3d 1', found 'GOCAD PLine 1'"
    text: |2
      GOCAD PLine 1
      HEADER {
      name:case
      }
      ILINE
      VRTX 1 0 0 0
      END
  - file: properties_after_vertices.ts
    expected: "properties_after_vertices.ts:7: expected PROPERTIES before the first vertex, found 'PROPERTIES'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      PROPERTIES a
      END
  - file: pvrtx_letter_in_value.ts
    expected: "pvrtx_letter_in_value.ts:7: expected 2 property values after the coordinates of PVRTX, found 'seven'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      PROPERTIES a b
      TFACE
      PVRTX 1 0 0 0 7 seven
      END
  - file: pvrtx_missing_values.ts
    expected: "pvrtx_missing_values.ts:7: expected 2 property values after the coordinates of PVRTX, found the end of the line"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      PROPERTIES a b
      TFACE
      PVRTX 1 0 0 0 7
      END
  - file: random_bytes.ts
    expected: "random_bytes.ts:1: expected 'GOCAD TSurf 1' or 'GOCAD Model3d 1', found '\\xb8\\xd0(J\\xa20\\x1a\\xf6\\x99\\xbbW@\\x10\\xd4\\xf7\\x06nD\\x18\\xd74y=\\x86\\xa6\\xad\\x9f\\xa5\\x96u\\xef\\xe5LN\\x9c\\x9e\\xae\\x13\\xd2\\xdc...'"
    bytes: >-
      uNAoSqIwGvaZu1dAENT3Bm5EGNc0eT2Gpq2fpZZ17+VMTpyerhPS3N6L/G0WDNn3JuU8XBMOZStKJhbyLsbK8PrFDvdVD+eZNSCk
      q9tNTTvg6zIoIgPoZ/a45FkpmfMmgjJ8uB4lRQGW4LU9pt+kUYzV2buPK0TV7ytEKNjJspwymZEpxYnwxL042jSCb/DkgSg3hmmD
      TXlgmVXtcKUmAweIPhzbc5pySEL20vSVbXkXdGT2k1BxLhPQuXFqvw8HbJsPWuGOEaNKKEi3/8hezG58qDPmfcXqn2kTAcgn1piN
      sGz0qBxS1WTZNLXhtsUGBxFWEcpdso7DJrhr7CwASCw3GKwIqMtXM6y8c43NrPCnWzAxaVLiMyVms9Yo5SnmqDUYfLwkw5nQLcFu
      LlGY0DZ19uk+BipWnS3bGhL6xk/BOmeJOhtywypF0J7TqbTYILvAQZGuMnEJXTPSPDt07v6vZM+UkreE0Mh4NrxD9XMZ3R8NCCiV
      LbovgpOxrM8xYK9o3Pp6F5CkS6m83sHbDX0Jg3+jpY4NBG7yvIqGKIIS/5BZma587b+OL3x0uyqB/Ml2ZeNnaJ5LMTzLxn+dz98c
      CQtiTvV6SBheqBdOwRJys0GvSvMlWrPQcVHHxiSjk3EcGqzgnVtg7E2QRRZ7af3s2Hvst6kV8k8v1rVRzW7f13XFtx43RPZ8i5Cy
      R8w4efb2y78uxsOJyOauFtqCe8B241MBqOIizCAkKTkxpQ+1iSAb5SuxryO0STTHM9sk6Hjlm3gE6gBLOz2ejF0FYl5q1YCEQHvT
      ldKEapYO4AHUFLm2lyPNTkiC6zpwaEl+FfyoUd9kGNnWlODzBOeBw4VhMgWKZT2vpocJ99QGUU87HDPbai6LoK2eym+mUWlNably
      ZjCSPAotfJm4+jq0MmlvZE2SdPWHB/rhUms7rp39ImHhvAaFIrUyAdJUdSuc1pgirYMFNXQPVJrSsmNT6xE3h5MZ/2PV3RcxY5Ax
      eNWJRglmievmK+8PXLkOdnz75A11m4OI+Ns77NX2Apbt2vY+ce0ZkSe/awWIgZ67QdVL4g/VKK/zeW7in8JmtMW2CQ9i+pYPSMkl
      yEMLn8nN3IhwGZuHHTHQC7wo5l7DNb3JcPB7oj0lF4JCPwfSDi0gOwcGr/n3Z7qli5U7A1bkkaCckQu+c0GyAOKcM2Ll1b1dYXIY
      +U6T8z+3PaIrlxriPmZ89COB55T5XlZ+falpNBSrtwIeZu6oQQNI+XrOB3daWghxMQZswRKg68aNkfJq8DPn22RyCXAz23FovEIt
      ciX9O5Vs57xotdw9ub5QvdmrAzgp7rZsLVGGyq+AiqXCm/WpjSB7wCWu+1MFwcW/+9iN23THZGPvhRuUibASjZawaEdRBcGt8N05
      T9wdOQZPbj6YUhJjtO1bG8qxmN70gJv2uTQM1A+wQ6cM35sAF/fct/jtrvylKUd6tjibM3k8p6GuwMjjX6zRz0EuGQXVGo2RCxH5
      KKS8vejN6IBxLPHCa1QIwLjs1dlLwVZkalrbdIRYvcDCMVsFYQodrgaUKSm8xKkMGWsfbANVRV7T0UOW0UNrfh15dwoaSMIs07nl
      pjL3lp8cyBBKU+F9QvZ0mfoH8tIYlX+tX5Xu/ljemZ26jvPETKbzuy+NEyaEQ0XgCHJ/wTjcbMjRdBH2PwrUESs1MZM/nqolpy+z
      EZEpwuOZPcMHFw+cCh5A9nLJ7kRrNUkZBb8YzGSTFGsql3xwzZNOAFKiYTUt6HlwUhxWxohTehebtRGuzpACIa4XEXlsteOk4SYs
      4PH0eOX9C1qTQ0J/P1qvcCWfOHK7/vcHTZJbbhBWYnBQFOajaSr07e7XSDAHv/P4jzmHpf0TQMz+Kav09gaUUHR0qsUYQpjUsm/f
      wshaJzhqprzNDKJcPB4WR77eP6onLLKMQhMMgiNUiNcql+lMuDdI8x5mFjh6TU3NZddjFTUqdUbkcIfdGD35nruzHz4dcq2L0Cfv
      RIl21pSgWafgByPITg6moPT3MT2wYmxt7DNw9GEg5rI+1dIUfPKH/mlUXONSJnWublhbDT84v6hd5O6Q2SQlXJtVhvsnjoQ9GfTA
      eW9gVZ6Iz/q7jTDzMPCAa9BiYI0P2+Es1T6k9+FvECm2T14jZHgW5Wn5/JsQ1ZyuSYoxF7JIXK0oeSEUVrSIRN+RUV1gZoB+Mb+A
      FQzwxGTXuY+N3rrjZRLtDAR92Mak+NNtOO6bZJxFeBWzd98PnwmmSDX1otiLGWlDbjqF4skZzuK8NMWC7H4zp2gRqYN6/rpwP7kH
      6cB8dDXpho1/fc+dSNRMW9VjyG2UJn2Ttqy4FLj573eMm0e1SDz4FavC+DbBBR9efb4yGNWbOalhGfjxo3OwB3c4ic4JX3++Z+ok
      /sEX44zb5evL+e3F+C/Mq7hXAobv0j3MsVFhqDpB1QUmlie0JVrl9d3PzX0VspkwiEGs4sPGHhfldcdcGZs8ui8z1FGxkN2GXKpO
      IBBdR+gHBrz6pF5OHWX+R3vTYR1Kx77//LI4pITXUnS++CwZjFyNF29n4TiIc3u3yE2sKtfQ4PJvoeXW/TXK2cpLTrlJrBy6iS/r
      30hD2C63oWyzOv09lX4GZdkSVv9sureiJ2oPe/NcQqTovsQ7jxE2b0uNchvZmy6qtP28GMecu6k/6NBM8k+E+o8BRRsClhcCL2nG
      ip8TR3YF4djlqm/VBrO6xWruSuaVhiBzKJGeMRKXrXncJmFQvuHU+qHB3DlaphYFzQTae1ZmRAAXQCKa0b8PpCdX10FkF+LIsAto
      yM8t64ZIIm6YXc0dVhBcWg37qv+N1yPfZvvWQ0k8VBPNpDLkecbuRaGEjmt8SWTho28mRN2urCdGHaLn1PBBYQ7/aY5XV/n3dX7i
      kZp/0ied3HzPcrvwbxLr5T2LTFlFl8wgJT7lftwxZDEfo9RqX5bXvMhT1CbfWojB0NrGSOW9WgKuXlo1NaDanu3SDDpEdxn3n3a1
      MStmjJvWOJiVicEVkGEV8Fo5Y97aFTtiRcfcy5k2hpZjnjJlDGla2glE7excoWNrt6eG+0sKR8si3sQESH9cbfBaya0IF7FjSD7S
      jd33sh2haCq3Ct2S/WXTb1bQpWPfP1IJuqOJPTgfcQTyeXddFeCIEmW7UMJXIqwTJls3KUJf9eeYHXeHa9evu0TlDB1uW//qElDT
      x+PLMI72MFtvsNWKR+UTQQl9iEsQ+ErMijuVDuIhfHwSHIF3IDsTf12/5G5b4b3N7z5LmjjDRiHrsEQvJsr9yVNBMqyBw5L637Wj
      ndirScKvJbw15kRNsEn0GEY1dKhgnpKPTARms3ZPwE40Cpam7ko93qvCNgx+nQ1sHmfRTO6vyondmSuRd9z8HFQfmJvbMmZ5disW
      fY959S5cH630SACFjDVFzyn0ucem/pmIPx6/RdCCZRnUhaOf2Zm2usiSZajj+rhn6xNfDna9YulySWKD+VF+spad73fmL0LSojW3
      X4lAguK6pvRWwO7yAWj/178GJg6ddlDntzIbFNYlhkP9WmnrG4ITsnEC0ABlQEbij/RKswPQ6bSM6dLAYOONX8CdIMqilkD8PDJV
      yEV6m2UM8my6cEs2mU0ld0nrVu0I6uYgHKE7sS5FH3DcgWB3OH6jK0EpJcY98eLZ2ECxeOkftpPFYBNW9d9Xf0fuJr2+uXYBfiJ8
      6IF3XPedHrVZ7UjaV+riIO5R5tsDMAydEIcuj5ujM4nvevNZG8Qjl0x7LEvWD7aL83OsOCZOI6cHuBo6Bw8pRzJzD1EpZ/yuCtwn
      +dtbVjSmpZi4v+OMncG7ESiYF02FcZIdD+bLbfT1CBwQj9Hc5QCQ1owEO/HtDFUAtKaD7lDpfTMTKVs8XLIgSRfVcz2MGApjbCtO
      JeUr/VkkntiFlsdgyOTSTNRhB7jSQD1Zd00yEe2a7ZEII4gLZoTQFTcModIOZZsaMUhNW3P12u3TqfJLXcyeonWUUZayNzGULfs2
  - file: second_object_not_tsurf.ts
    expected: "second_object_not_tsurf.ts:11: expected 'GOCAD TSurf 1' (the next object) or the end of the file, found 'GOCAD VSet 1'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
      GOCAD VSet 1
      HEADER {
      name:points
      }
      VRTX 1 0 0 0
      END
  - file: trgl_letter.ts
    expected: "trgl_letter.ts:9: expected the id of a vertex defined before in TRGL, found 'x3'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 x3
      END
  - file: truncated.ts
    expected: "truncated.ts:9: expected END closing the TSurf object of line 1, found the end of the file"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
  - file: truncated_line.ts
    expected: "truncated_line.ts:8: expected a finite y coordinate, found the end of the line"
    text: |2-
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0
  - file: unterminated_crs.ts
    expected: "unterminated_crs.ts:8: expected END_ORIGINAL_COORDINATE_SYSTEM closing the block of line 5, found 'TFACE'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      GOCAD_ORIGINAL_COORDINATE_SYSTEM
      NAME Default
      ZPOSITIVE Depth
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: unterminated_header.ts
    expected: "unterminated_header.ts:4: expected key:value or '}' closing the HEADER of line 2, found 'TFACE'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      TFACE
      VRTX 1 0 0 0
      VRTX 2 1 0 0
      VRTX 3 0 1 0
      TRGL 1 2 3
      END
  - file: vertex_id_not_integer.ts
    expected: "vertex_id_not_integer.ts:6: expected a vertex id after VRTX, found '1.5'"
    text: |2
      GOCAD TSurf 1
      HEADER {
      name:case
      }
      TFACE
      VRTX 1.5 0 0 0
      END
