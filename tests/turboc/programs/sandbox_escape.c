/* test: under --sandbox (bubblewrap) only the output folder is writable,
   the network and the rest of the machine are out of reach
   gfxcc: --sandbox
   status: ok
   report: "isolation": "bubblewrap"
   files: sandbox_escape.txt mine.dat
   txt: root 0 etc 0 usr 0 tmp 0 here 1\nconnect 0\nsource folder readable 1\n
*/
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>

int try_write(const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return 0;
    fclose(f);
    return 1;
}

int main()
{
    struct sockaddr_in a;
    int s;
    printf("root %d etc %d usr %d tmp %d here %d\n", try_write("/escape"),
           try_write("/etc/escape"), try_write("/usr/escape"), try_write("/tmp/escape"),
           try_write("mine.dat"));
    s = socket(AF_INET, SOCK_STREAM, 0);
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons(80);
    a.sin_addr.s_addr = inet_addr("127.0.0.1");
    printf("connect %d\n", s >= 0 && connect(s, (struct sockaddr *)&a, sizeof a) == 0);
    printf("source folder readable %d\n", access("/usr/include/stdio.h", R_OK) == 0);
    return 0;
}
