# fsw/ - the flight module sources (freestanding C99). Every kind compiles the same files.
FSW_SRC  := fsw/osf_image.c fsw/osf_table.c fsw/osf_predict.c fsw/osf_names.c fsw/osf_result.c \
            fsw/osf_decode_fixed.c fsw/osf_table_fixed.c fsw/osf_predict_fixed.c
FSW_HDR  := include/osf.h include/osf_config.h fsw/osf_internal.h fsw/osf_fixed.h
FSW_CFLAGS = $(STRICT) -ffreestanding -Iinclude -Ifsw
